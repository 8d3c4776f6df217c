#include "experts/scene_expert.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "detail/damped_least_squares.h"
#include "detail/scene_model.h"
#include "detail/seeded_random.h"

namespace ssosil_sim {

namespace {

class SceneExpert : public Expert {
 public:
  explicit SceneExpert(const SceneSpec& spec) : spec_(spec), scene_(spec), rng_(0) {
    data_.reset(mj_makeData(scene_.model.get()));
    jacobian_.assign(3 * scene_.model->nv, 0.0);
    // Only the axes the success rule measures: the others are left free.
    for (int r = 0; r < 3; ++r)
      if (spec_.success_axes[r]) axes_.push_back(r);
  }

  void reset(std::uint32_t seed) override { rng_.seed(seed); }

  Action act(const EnvState& state) override {
    const std::vector<double> command = continuousCommand(state);
    if (!spec_.discrete()) {
      Action out;
      out.type = ActionType::Continuous;
      out.continuous.assign(command.begin(), command.end());
      return out;
    }
    int best = 0;
    double best_distance = INFINITY;
    for (std::size_t k = 0; k < spec_.moves.size(); ++k) {
      double d = 0.0;
      for (std::size_t i = 0; i < command.size(); ++i)
        d += (spec_.moves[k][i] - command[i]) * (spec_.moves[k][i] - command[i]);
      if (d < best_distance) {
        best_distance = d;
        best = static_cast<int>(k);
      }
    }
    return Action::makeDiscrete(best);
  }

 private:
  std::vector<double> continuousCommand(const EnvState& state) {
    const mjModel* m = scene_.model.get();
    mjData* d = data_.get();
    const std::size_t dims = static_cast<std::size_t>(spec_.commandDim());
    // Noise is drawn for every dimension on every call: the sequence depends only on the seed
    // and the number of calls.
    std::vector<double> noise(dims);
    for (double& n : noise) n = spec_.expert_noise * detail::gaussian(rng_);
    std::vector<double> out(dims, 0.0);
    if (static_cast<int>(state.joint_positions.size()) != m->nq ||
        static_cast<int>(state.joint_velocities.size()) != m->nv)
      return out;  // not a state of this scene
    std::copy(state.joint_positions.begin(), state.joint_positions.end(), d->qpos);
    std::copy(state.joint_velocities.begin(), state.joint_velocities.end(), d->qvel);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_transmission(m, d);
    mj_jacSite(m, d, jacobian_.data(), nullptr, scene_.effector);

    const Vec3 p = scene_.effectorPosition(d);
    const double err[3] = {state.goal_position.x - p.x, state.goal_position.y - p.y,
                           state.goal_position.z - p.z};
    const int nv = m->nv;
    if (spec_.effectorVelocity()) {
      // The action is the effector's velocity: PD on the error along each velocity axis,
      // scaled as a whole into [-1, 1] so that the effector keeps its straight line.
      double largest = 1.0;
      for (std::size_t i = 0; i < dims; ++i) {
        const int axis = spec_.effector_velocity_axes[i];
        const mjtNum* row = jacobian_.data() + axis * nv;
        double v = 0.0;
        for (int c = 0; c < nv; ++c) v += row[c] * d->qvel[c];
        out[i] = spec_.expert_kp * err[axis] - spec_.expert_kd * v;
        largest = std::max(largest, std::fabs(out[i]));
      }
      for (std::size_t i = 0; i < dims; ++i)
        out[i] = std::clamp(out[i] / largest + noise[i], -1.0, 1.0);
      return out;
    }
    const int k = static_cast<int>(axes_.size());
    mjtNum force[3] = {0, 0, 0};
    for (int i = 0; i < k; ++i) {
      const mjtNum* row = jacobian_.data() + axes_[i] * nv;
      double v = 0.0;
      for (int c = 0; c < nv; ++c) v += row[c] * d->qvel[c];
      force[i] = spec_.expert_kp * err[axes_[i]] - spec_.expert_kd * v;
    }
    // tau = J^T (J J^T + damping I)^-1 F over those axes.
    const std::vector<double> tau =
        detail::dampedLeastSquares(jacobian_, nv, axes_, spec_.expert_damping, force);

    // Along each actuator's transmission direction (its gear's size left out, so the gains
    // read as action per metre).
    for (std::size_t i = 0; i < dims; ++i) {
      const mjtNum* moment = d->actuator_moment + scene_.actuators[i] * nv;
      double norm2 = 0.0;
      for (int c = 0; c < nv; ++c) norm2 += moment[c] * moment[c];
      const double norm = std::sqrt(norm2);
      double a = 0.0;
      if (norm > 0.0)
        for (int c = 0; c < nv; ++c) a += (moment[c] / norm) * tau[c];
      out[i] = std::clamp(a + noise[i], -1.0, 1.0);
    }
    return out;
  }

  SceneSpec spec_;
  detail::SceneModel scene_;
  detail::DataPtr data_;
  std::vector<mjtNum> jacobian_;
  std::vector<int> axes_;  // the success rule's axes (0 x, 1 y, 2 z)
  std::mt19937 rng_;
};

}  // namespace

std::unique_ptr<Expert> makeSceneExpert(const SceneSpec& spec) {
  return std::make_unique<SceneExpert>(spec);
}

}  // namespace ssosil_sim
