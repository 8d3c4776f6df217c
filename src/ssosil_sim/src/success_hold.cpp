#include "ssosil_sim/success_hold.h"

#include <string>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {

SuccessHold::SuccessHold(int hold_steps) : hold_steps_(hold_steps) {
  if (hold_steps < 1) {
    throw ConfigError("success_hold_steps must be >= 1, got " + std::to_string(hold_steps));
  }
}

void SuccessHold::reset() {
  run_ = 0;
  met_ = false;
}

bool SuccessHold::update(bool within_radius) {
  run_ = within_radius ? run_ + 1 : 0;
  if (run_ >= hold_steps_) met_ = true;
  return met_;
}

}  // namespace ssosil_sim
