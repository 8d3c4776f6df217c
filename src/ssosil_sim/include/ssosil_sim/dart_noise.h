#pragma once

#include <cstdint>
#include <random>

#include "ssosil_sim/types.h"

namespace ssosil_sim {

// DART-style collection noise: the action the sim executes is perturbed while the demo
// records the expert's clean action as its label, so demos show the expert recovering from
// the states a slightly wrong policy drifts into. Pointmass: Gaussian noise of stddev
// `level` on each force component, clipped to [-1, 1]. Pinpad: with probability `level`
// the move is replaced by a uniformly random one.
class DartNoise {
 public:
  explicit DartNoise(double level = 0.0);  // throws ConfigError unless level is in [0, 1]

  // Seeds the noise from the episode seed, so a demo stays a function of (task, seed).
  void reset(std::uint32_t seed);
  bool enabled() const { return level_ > 0.0; }
  double level() const { return level_; }
  // The action to execute for the clean expert action; the clean one itself when disabled.
  Action perturb(const Action& clean);

 private:
  double level_;
  std::mt19937 rng_;
};

}  // namespace ssosil_sim
