#pragma once

#include <cstdint>
#include <memory>
#include <random>

#include "ssosil_sim/expert.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {

// Pinpad expert: walks a shortest grid path to the task's first pad, then to the second,
// never stepping on any other pad (walking on the pad it stands on or heads for is fine).
// Among equally short moves it picks at random, from a generator seeded by reset().
class PinPadExpert : public Expert {
 public:
  PinPadExpert();
  void reset(std::uint32_t seed) override;
  // Returns no-op when the episode is done or the state is not a pinpad episode.
  Action act(const EnvState& state) override;

 private:
  std::mt19937 rng_;
};

std::unique_ptr<Expert> makePinPadExpert();

}  // namespace ssosil_sim
