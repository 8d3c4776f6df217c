#include "ssosil_sim/teleop_mapping.h"

#include <algorithm>
#include <string>

#include "ssosil_sim/errors.h"
#include "ssosil_sim/pin_pad_layout.h"
#include "ssosil_sim/scene_spec.h"

namespace ssosil_sim {
namespace teleop {

KeyBindings KeyBindings::pointMass() {
  KeyBindings b;
  b.type = ActionType::Continuous;
  b.push = {std::vector<float>{0, 1}, {0, -1}, {-1, 0}, {1, 0}};
  return b;
}

KeyBindings KeyBindings::pinPad() {
  KeyBindings b;
  b.type = ActionType::Discrete;
  b.moves = {pin_pad::UP, pin_pad::DOWN, pin_pad::LEFT, pin_pad::RIGHT, pin_pad::NOOP};
  return b;
}

KeyBindings KeyBindings::forEnv(const std::string& env, const SceneSpec& spec) {
  if (env == "pinpad") return pinPad();
  if (env == "pointmass") return pointMass();
  const KeyBindings b = scene(spec);
  if (!b.any())
    throw ConfigError(spec.path +
                      ": no teleop keys (add teleop: {up: ..., down: ..., left: ..., right: ...})");
  return b;
}

KeyBindings KeyBindings::scene(const SceneSpec& spec) {
  KeyBindings b;
  b.type = spec.discrete() ? ActionType::Discrete : ActionType::Continuous;
  for (int k = 0; k < 4; ++k)
    b.push[k].assign(spec.teleop_push[k].begin(), spec.teleop_push[k].end());
  b.moves = spec.teleop_moves;
  return b;
}

bool KeyBindings::any() const {
  for (const auto& p : push)
    if (!p.empty()) return true;
  for (int m : moves)
    if (m >= 0) return true;
  return false;
}

TeleopMapping::TeleopMapping(ActionType type, double hold_seconds, double force)
    : TeleopMapping(type == ActionType::Discrete ? KeyBindings::pinPad() : KeyBindings::pointMass(),
                    hold_seconds, force) {}

TeleopMapping::TeleopMapping(const KeyBindings& bindings, double hold_seconds, double force)
    : type_(bindings.type), bindings_(bindings), hold_seconds_(hold_seconds), force_(force) {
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

bool TeleopMapping::press(Key key, double now) {
  if (!isMove(key)) return true;
  if (type_ == ActionType::Discrete) {
    const int move = bindings_.moves[key == Key::Space ? 4 : index(key)];
    if (move < 0) return true;  // a key this env gives no move
    if (moves_.size() >= MAX_QUEUED_MOVES) return false;
    moves_.push_back(move);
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

std::optional<Action> TeleopMapping::next(double now) {
  if (type_ == ActionType::Continuous) {
    std::size_t dims = 0;
    for (const auto& p : bindings_.push) dims = std::max(dims, p.size());
    Action a;
    a.type = ActionType::Continuous;
    a.continuous.assign(dims, 0.0f);
    for (Key key : {Key::Up, Key::Down, Key::Left, Key::Right}) {
      const auto& push = bindings_.push[index(key)];
      if (!held(key, now)) continue;
      for (std::size_t i = 0; i < push.size(); ++i)
        a.continuous[i] += static_cast<float>(force_) * push[i];
    }
    for (float& v : a.continuous) v = std::clamp(v, -1.0f, 1.0f);
    return a;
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
