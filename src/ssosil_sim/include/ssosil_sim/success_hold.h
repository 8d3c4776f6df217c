#pragma once

namespace ssosil_sim {

// The pointmass success rule: the agent has stayed within the target's radius for
// `hold_steps` consecutive steps. Once met it stays met for the rest of the episode, even if
// the agent leaves again (the episode normally ends there).
class SuccessHold {
 public:
  explicit SuccessHold(int hold_steps);  // throws ConfigError for hold_steps < 1

  void reset();
  // Records the state after one step; returns whether the rule has been met.
  bool update(bool within_radius);
  bool met() const { return met_; }
  int consecutiveSteps() const { return run_; }

 private:
  int hold_steps_;
  int run_ = 0;
  bool met_ = false;
};

}  // namespace ssosil_sim
