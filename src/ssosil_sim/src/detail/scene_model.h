#pragma once
// A scene file's MuJoCo model with every name the file uses resolved to an id: shared by the
// scene environment and the generic expert. Private: includes mujoco.h.

#include <mujoco/mujoco.h>

#include <vector>

#include "detail/mj_model.h"
#include "ssosil_sim/scene_spec.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {
namespace detail {

struct SceneModel {
  // Loads spec.model_path and resolves the file's names. Throws ConfigError "<task file>:
  // <item>: ..." for a model MuJoCo refuses or a name the model lacks.
  explicit SceneModel(const SceneSpec& spec);

  ModelPtr model;
  int camera = -1;
  int effector = -1;                     // site
  std::vector<int> actuators;            // per action dimension
  std::vector<double> ctrl_lo, ctrl_hi;  // their ctrlrange
  std::vector<int> reset_qpos;           // qpos address of each reset joint
  std::vector<int> object_bodies;
  // object_geoms[b][s]: the geom of shape s in object body b; with no shapes, every geom of
  // the body (one entry).
  std::vector<std::vector<std::vector<int>>> object_geoms;
  std::vector<std::vector<int>> shape_group;  // each object geom's own group (shown)
  // Per task and goal: the body or site id of a fixed goal; -1 for an object goal.
  std::vector<std::vector<int>> goal_ids;

  // Control value of an actuator for a normalised value in [-1, 1] (centre + a * half range:
  // exactly `a` for a ctrlrange of [-1, 1]).
  double ctrl(int dim, double normalised) const {
    return 0.5 * (ctrl_lo[dim] + ctrl_hi[dim]) + normalised * 0.5 * (ctrl_hi[dim] - ctrl_lo[dim]);
  }
  // Effector position; needs the data's kinematics to be current.
  Vec3 effectorPosition(const mjData* d) const {
    const mjtNum* p = d->site_xpos + 3 * effector;
    return Vec3{p[0], p[1], p[2]};
  }
};

}  // namespace detail
}  // namespace ssosil_sim
