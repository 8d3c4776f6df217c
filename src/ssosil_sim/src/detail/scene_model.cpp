#include "detail/scene_model.h"

#include <string>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {
namespace detail {

namespace {

const char* typeWord(int type) {
  switch (type) {
    case mjOBJ_CAMERA:
      return "camera";
    case mjOBJ_SITE:
      return "site";
    case mjOBJ_BODY:
      return "body";
    case mjOBJ_GEOM:
      return "geom";
    case mjOBJ_JOINT:
      return "joint";
    case mjOBJ_ACTUATOR:
      return "actuator";
    default:
      return "element";
  }
}

}  // namespace

SceneModel::SceneModel(const SceneSpec& spec) {
  try {
    model = loadModel(spec.model_path, "scene");
  } catch (const RenderError& e) {
    throw ConfigError(spec.path + ": model: " + e.what());
  }
  const mjModel* m = model.get();
  auto require = [&](int type, const std::string& name, const std::string& item) {
    const int id = findId(m, type, name);
    if (id < 0)
      throw ConfigError(spec.path + ": " + item + ": the model '" + spec.model_path + "' has no " +
                        typeWord(type) + " '" + name + "'");
    return id;
  };

  camera = require(mjOBJ_CAMERA, spec.camera, "camera.name");
  effector = require(mjOBJ_SITE, spec.effector, "effector");
  for (std::size_t i = 0; i < spec.actuators.size(); ++i) {
    const std::string item = "action.actuators[" + std::to_string(i) + "]";
    const int id = require(mjOBJ_ACTUATOR, spec.actuators[i], item);
    if (!m->actuator_ctrllimited[id])
      throw ConfigError(spec.path + ": " + item + ": actuator '" + spec.actuators[i] +
                        "' has no ctrlrange to map [-1, 1] onto (set ctrllimited and ctrlrange)");
    actuators.push_back(id);
    ctrl_lo.push_back(m->actuator_ctrlrange[2 * id]);
    ctrl_hi.push_back(m->actuator_ctrlrange[2 * id + 1]);
  }
  for (const std::string& joint : spec.reset_joints) {
    const int id = require(mjOBJ_JOINT, joint, "reset.joints." + joint);
    if (m->jnt_type[id] != mjJNT_HINGE && m->jnt_type[id] != mjJNT_SLIDE)
      throw ConfigError(spec.path + ": reset.joints." + joint +
                        ": only hinge and slide joints can be drawn");
    reset_qpos.push_back(m->jnt_qposadr[id]);
  }

  const SceneObjects& o = spec.objects;
  for (std::size_t b = 0; b < o.bodies.size(); ++b) {
    const std::string item = "objects.bodies[" + std::to_string(b) + "]";
    const int body = require(mjOBJ_BODY, o.bodies[b], item);
    object_bodies.push_back(body);
    std::vector<std::vector<int>> geoms;
    if (o.shape_suffixes.empty()) {
      std::vector<int> all;
      for (int g = 0; g < m->body_geomnum[body]; ++g) all.push_back(m->body_geomadr[body] + g);
      if (all.empty())
        throw ConfigError(spec.path + ": " + item + ": body '" + o.bodies[b] + "' has no geom");
      geoms.push_back(all);
    } else {
      for (std::size_t s = 0; s < o.shape_suffixes.size(); ++s) {
        const std::string geom = o.bodies[b] + o.shape_suffixes[s];
        const int id = require(mjOBJ_GEOM, geom, "objects.shapes." + o.shape_names[s]);
        if (m->geom_bodyid[id] != body)
          throw ConfigError(spec.path + ": objects.shapes." + o.shape_names[s] + ": geom '" + geom +
                            "' is not in body '" + o.bodies[b] + "'");
        geoms.push_back({id});
      }
    }
    std::vector<int> groups;
    for (const auto& shape : geoms)
      for (int g : shape) groups.push_back(m->geom_group[g]);
    shape_group.push_back(groups);
    object_geoms.push_back(geoms);
  }

  for (std::size_t t = 0; t < spec.tasks.size(); ++t) {
    std::vector<int> ids;
    for (std::size_t g = 0; g < spec.tasks[t].goals.size(); ++g) {
      const SceneGoal& goal = spec.tasks[t].goals[g];
      const std::string item = "tasks[" + std::to_string(t) + "].goal[" + std::to_string(g) + "]";
      if (goal.type == SceneGoal::Type::Body) {
        ids.push_back(require(mjOBJ_BODY, goal.name, item + ".body"));
      } else if (goal.type == SceneGoal::Type::Site) {
        ids.push_back(require(mjOBJ_SITE, goal.name, item + ".site"));
      } else {
        ids.push_back(-1);
      }
    }
    goal_ids.push_back(ids);
  }
}

}  // namespace detail
}  // namespace ssosil_sim
