#pragma once

#include <cstdint>
#include <memory>
#include <random>

#include "ssosil_sim/expert.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {

// Pointmass expert: a PD controller on the privileged state toward the target
// (object_positions[0]), plus small Gaussian noise so demonstrations are not all identical,
// clipped to the action range. The noise generator is seeded by reset().
class PointMassExpert : public Expert {
 public:
  struct Gains {
    double kp = 6.0;            // per metre of position error
    double kd = 2.5;            // per m/s of velocity
    double noise_stddev = 0.1;  // in action units, before clipping
  };

  PointMassExpert();
  explicit PointMassExpert(const Gains& gains);
  void reset(std::uint32_t seed) override;
  // Returns a zero action when the state has no target (not a pointmass episode).
  Action act(const EnvState& state) override;

 private:
  Gains gains_;
  std::mt19937 rng_;
};

std::unique_ptr<Expert> makePointMassExpert();

}  // namespace ssosil_sim
