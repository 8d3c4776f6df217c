#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "ssosil_sim/teleop_keys.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {

struct SceneSpec;

namespace teleop {

// What each key does in one environment.
struct KeyBindings {
  ActionType type = ActionType::Continuous;
  // Continuous: the action a held key adds (up, down, left, right), times the force; the sum
  // over held keys is clamped to [-1, 1].
  std::array<std::vector<float>, 4> push;
  // Discrete: the move of up, down, left, right and space; -1 where the key makes none.
  std::array<int, 5> moves = {-1, -1, -1, -1, -1};

  static KeyBindings pointMass();                   // right +x, up +y (as the image shows them)
  static KeyBindings pinPad();                      // one cell per press, space waits
  static KeyBindings scene(const SceneSpec& spec);  // the scene file's `teleop`
  // The bindings of env "pointmass", "pinpad" or "scene" (`spec`'s); throws ConfigError for
  // a scene file that binds no key.
  static KeyBindings forEnv(const std::string& env, const SceneSpec& spec);
  bool any() const;  // whether a key does anything
};

// Turns key presses into actions of one environment.
//
// Pointmass (continuous): terminals report key repeats, never releases, so a movement key
// counts as held for `hold_seconds` after its last press. The force is `force` along each
// axis with a held key (up = +y, right = +x, as the image shows them), opposite keys held
// together cancel, and space lets go of every key.
// Pinpad (discrete): every movement key press is one move (space = no-op), queued until an
// observation takes it.
class TeleopMapping {
 public:
  static constexpr std::size_t MAX_QUEUED_MOVES = 64;

  // Throws ConfigError unless hold_seconds > 0 and force is in (0, 1].
  TeleopMapping(ActionType type, double hold_seconds = 0.25, double force = 1.0);
  TeleopMapping(const KeyBindings& bindings, double hold_seconds, double force);

  // Records a key pressed at `now` (seconds on any steady clock). Reset and quit are not
  // movement and are ignored here. Returns false when a pinpad move did not fit the queue.
  bool press(Key key, double now);

  // The action for the next observation: pointmass, always one (zero force when no key is
  // held); pinpad, the oldest queued move, if any.
  std::optional<Action> next(double now);

  bool held(Key key, double now) const;
  std::size_t queuedMoves() const { return moves_.size(); }

  // Forgets held keys and queued moves (a new episode).
  void clear();

  ActionType actionType() const { return type_; }

 private:
  static int index(Key key);  // into last_press_: up, down, left, right

  ActionType type_;
  KeyBindings bindings_;
  double hold_seconds_;
  double force_;
  std::array<std::optional<double>, 4> last_press_;
  std::deque<int> moves_;
};

}  // namespace teleop
}  // namespace ssosil_sim
