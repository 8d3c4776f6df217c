#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <optional>

#include "ssosil_sim/teleop_keys.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {
namespace teleop {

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

  // Records a key pressed at `now` (seconds on any steady clock). Reset and quit are not
  // movement and are ignored here. Returns false when a pinpad move did not fit the queue.
  bool press(Key key, double now);

  // The action for the next observation: pointmass, always one (zero force when no key is
  // held); pinpad, the oldest queued move, if any.
  std::optional<Action> next(double now);

  // Per axis -1, 0 or +1: the direction the held keys push (pointmass).
  Vec2 direction(double now) const;
  bool held(Key key, double now) const;
  std::size_t queuedMoves() const { return moves_.size(); }

  // Forgets held keys and queued moves (a new episode).
  void clear();

  ActionType actionType() const { return type_; }

  // The pinpad move of a key (0 no-op, 1 up, 2 down, 3 left, 4 right); none for r and q.
  static std::optional<int> pinPadMove(Key key);

 private:
  static int index(Key key);  // into last_press_: up, down, left, right

  ActionType type_;
  double hold_seconds_;
  double force_;
  std::array<std::optional<double>, 4> last_press_;
  std::deque<int> moves_;
};

}  // namespace teleop
}  // namespace ssosil_sim
