#include "ssosil_sim/teleop_session.h"

namespace ssosil_sim {
namespace teleop {

TeleopSession::KeyResult TeleopSession::press(Key key, double now) {
  if (key == Key::Quit) return KeyResult::QUIT;
  if (key == Key::Reset) return KeyResult::NEW_EPISODE;
  if (over()) return KeyResult::OVER;
  if (!mapping_.press(key, now)) return KeyResult::DROPPED;
  engaged_ = true;
  return KeyResult::TAKEN;
}

void TeleopSession::startEpisode(std::uint64_t episode) {
  mapping_.clear();
  episode_ = episode;
  latest_.reset();
  answered_.reset();
  engaged_ = false;
  reported_end_ = false;
}

TeleopSession::StatusResult TeleopSession::observe(const Observation& o) {
  // An earlier episode, or one someone else started.
  if (o.episode != episode_) return StatusResult::OTHER_EPISODE;
  latest_ = o;
  if (!o.done) return StatusResult::ONGOING;
  if (reported_end_) return StatusResult::ALREADY_ENDED;
  reported_end_ = true;
  return StatusResult::ENDED;
}

std::optional<TeleopSession::Answer> TeleopSession::next(double now) {
  if (!latest_ || latest_->done || !engaged_) return std::nullopt;
  if (answered_ && *answered_ == latest_->step) return std::nullopt;
  std::optional<Action> action = mapping_.next(now);
  if (!action) return std::nullopt;
  answered_ = latest_->step;
  return Answer{std::move(*action), latest_->step, latest_->stamp_ns};
}

std::string TeleopSession::helpLine(const std::string& env) const {
  if (env == "pinpad")
    return "Keys: arrows/WASD move one cell, space waits a step, r new episode, q quit.";
  if (discrete())
    return "Keys: arrows/WASD make the scene file's moves, space its no-op, r new episode, q "
           "quit.";
  return "Keys: arrows/WASD push (the sim waits for the first one), space lets go, "
         "r new episode, q quit.";
}

}  // namespace teleop
}  // namespace ssosil_sim
