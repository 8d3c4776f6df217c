#include "ssosil_sim/teleop_mapping.h"

#include <string>

#include "ssosil_sim/errors.h"
#include "ssosil_sim/pin_pad_layout.h"

namespace ssosil_sim {
namespace teleop {

TeleopMapping::TeleopMapping(ActionType type, double hold_seconds, double force)
    : type_(type), hold_seconds_(hold_seconds), force_(force) {
  if (!(hold_seconds > 0.0))
    throw ConfigError("hold_seconds must be > 0, got " + std::to_string(hold_seconds));
  if (!(force > 0.0 && force <= 1.0))
    throw ConfigError("force must be in (0, 1], got " + std::to_string(force));
}

int TeleopMapping::index(Key key) {
  switch (key) {
    case Key::Up:
      return 0;
    case Key::Down:
      return 1;
    case Key::Left:
      return 2;
    case Key::Right:
      return 3;
    default:
      return -1;
  }
}

std::optional<int> TeleopMapping::pinPadMove(Key key) {
  switch (key) {
    case Key::Space:
      return pin_pad::NOOP;
    case Key::Up:
      return pin_pad::UP;
    case Key::Down:
      return pin_pad::DOWN;
    case Key::Left:
      return pin_pad::LEFT;
    case Key::Right:
      return pin_pad::RIGHT;
    default:
      return std::nullopt;
  }
}

bool TeleopMapping::press(Key key, double now) {
  if (!isMove(key)) return true;
  if (type_ == ActionType::Discrete) {
    if (moves_.size() >= MAX_QUEUED_MOVES) return false;
    moves_.push_back(*pinPadMove(key));
    return true;
  }
  if (key == Key::Space) {
    last_press_.fill(std::nullopt);
    return true;
  }
  last_press_[index(key)] = now;
  return true;
}

bool TeleopMapping::held(Key key, double now) const {
  const int i = index(key);
  if (i < 0 || !last_press_[i]) return false;
  const double age = now - *last_press_[i];
  return age >= 0.0 && age < hold_seconds_;
}

Vec2 TeleopMapping::direction(double now) const {
  Vec2 d;
  d.x = (held(Key::Right, now) ? 1.0 : 0.0) - (held(Key::Left, now) ? 1.0 : 0.0);
  d.y = (held(Key::Up, now) ? 1.0 : 0.0) - (held(Key::Down, now) ? 1.0 : 0.0);
  return d;
}

std::optional<Action> TeleopMapping::next(double now) {
  if (type_ == ActionType::Continuous) {
    const Vec2 d = direction(now);
    return Action::makeContinuous(static_cast<float>(force_ * d.x),
                                  static_cast<float>(force_ * d.y));
  }
  if (moves_.empty()) return std::nullopt;
  const int move = moves_.front();
  moves_.pop_front();
  return Action::makeDiscrete(move);
}

void TeleopMapping::clear() {
  last_press_.fill(std::nullopt);
  moves_.clear();
}

}  // namespace teleop
}  // namespace ssosil_sim
