#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "ssosil_sim/teleop_keys.h"
#include "ssosil_sim/teleop_mapping.h"

namespace ssosil_sim {
namespace teleop {

// The rules of teleoperated episodes, without ROS: what a key does, which statuses belong to
// the episode, and when an observation is answered: once, with the stamp and step it came
// with, and only after the first movement key (the sim waits in lockstep until then).
class TeleopSession {
 public:
  explicit TeleopSession(TeleopMapping mapping) : mapping_(std::move(mapping)) {}

  enum class KeyResult {
    QUIT,         // the user quits
    NEW_EPISODE,  // the user asks for a new episode (the caller resets the sim)
    OVER,         // the episode has ended; only QUIT and NEW_EPISODE do anything
    DROPPED,      // a pinpad move that did not fit the queue
    TAKEN,        // a movement key, recorded
  };
  KeyResult press(Key key, double now);

  // The sim started `episode` (its reset answered): held keys and queued moves are forgotten.
  void startEpisode(std::uint64_t episode);

  struct Observation {
    std::uint64_t episode = 0;
    std::uint32_t step = 0;
    bool done = false;
    std::uint64_t stamp_ns = 0;
  };
  enum class StatusResult { OTHER_EPISODE, ONGOING, ENDED, ALREADY_ENDED };
  // A status of the sim; ENDED for the first one that ends the episode.
  StatusResult observe(const Observation& o);

  struct Answer {
    Action action;
    std::uint32_t step = 0;  // the observation's, observation_seq of the action
    std::uint64_t stamp_ns = 0;
  };
  // The action for the current observation, if it is not answered yet and a movement key
  // was pressed in this episode; nothing otherwise (or when a pinpad queue is empty).
  std::optional<Answer> next(double now);

  bool discrete() const { return mapping_.actionType() == ActionType::Discrete; }
  std::size_t queuedMoves() const { return mapping_.queuedMoves(); }
  bool over() const { return latest_ && latest_->done; }
  // The keys and what they do in env `env` ("pointmass", "pinpad" or a scene).
  std::string helpLine(const std::string& env) const;

 private:
  TeleopMapping mapping_;
  std::uint64_t episode_ = 0;
  std::optional<Observation> latest_;      // newest status of episode_
  std::optional<std::uint32_t> answered_;  // step of episode_ last answered
  bool engaged_ = false;                   // a movement key was pressed in this episode
  bool reported_end_ = false;
};

}  // namespace teleop
}  // namespace ssosil_sim
