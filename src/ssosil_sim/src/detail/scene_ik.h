#pragma once
// Inverse kinematics of a scene's effector site: the joint pose that puts the site on a goal,
// for the generic expert. Private: includes mujoco.h.

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "detail/mj_model.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {
namespace detail {

class SiteIk {
 public:
  // `axes`: which of x, y, z the goal constrains. Needs a model whose joints are all hinges
  // or slides (nq == nv); usable() says whether it is one.
  SiteIk(const mjModel* model, int site, const std::array<bool, 3>& axes);
  bool usable() const { return usable_; }

  // The pose nearest to `q` in joint space (hinges without limits wrap) among the solutions
  // found from `q` and from fixed spread-out starts; false where none reaches the goal.
  bool solve(const std::vector<double>& q, const Vec3& goal, std::vector<double>& pose);

  // pose - q per joint, the shortest way round for a hinge without limits.
  std::vector<double> difference(const std::vector<double>& pose,
                                 const std::vector<double>& q) const;

 private:
  bool descend(std::vector<double>& q, const Vec3& goal);

  const mjModel* model_;
  int site_;
  std::vector<int> axes_;
  bool usable_ = false;
  std::vector<bool> wraps_;  // per joint: an unlimited hinge
  std::vector<std::vector<double>> starts_;
  DataPtr data_;
  std::vector<mjtNum> jacobian_;
};

}  // namespace detail
}  // namespace ssosil_sim
