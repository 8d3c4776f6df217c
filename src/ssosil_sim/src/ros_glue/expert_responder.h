#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/SimState.h>

#include "ssosil_sim/dart_noise.h"
#include "ssosil_sim/expert.h"

namespace ssosil_sim {

// The expert's side of lockstep: at most one answer per observation. A subscriber can be
// handed the same latched `state` twice (once as the latched message when its connection
// comes up, once as the live publication racing with it); answering both would put a second
// label into the episode and, with DART, advance the noise generator, so a demo would depend
// on connection timing instead of only on (task, seed).
class ExpertResponder {
 public:
  struct Answer {
    ssosil_msgs::Action label;     // the clean expert action: what a demo records
    ssosil_msgs::Action executed;  // what the sim is sent (the label perturbed by DART)
  };

  // scene: the task file of a scene env (makeExpert's), empty for the built-ins;
  // demonstrator: who acts (makeDemonstrator's names), the env's expert by default.
  explicit ExpertResponder(const DartNoise& noise, std::string scene = "",
                           std::string demonstrator = "expert")
      : noise_(noise), scene_(std::move(scene)), demonstrator_(std::move(demonstrator)) {}

  // The answer to a new observation; nothing for one already answered (same episode and step)
  // or one of a finished episode. Throws what makeDemonstrator throws for an unknown env or
  // a demonstrator the env does not have (ConfigError).
  std::optional<Answer> answer(const ssosil_msgs::SimState& state);
  // States seen again after they were answered.
  std::uint64_t repeatedStates() const { return repeated_; }

 private:
  DartNoise noise_;
  std::string scene_;
  std::string demonstrator_;
  std::unique_ptr<Expert> expert_;
  std::string env_;
  std::uint64_t episode_ = 0;
  std::optional<std::uint32_t> answered_step_;  // the newest step answered in `episode_`
  std::uint64_t repeated_ = 0;
};

}  // namespace ssosil_sim
