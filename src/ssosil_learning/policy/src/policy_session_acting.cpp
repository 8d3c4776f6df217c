// PolicySession's two ways of acting: in lockstep with the sim (and its own episodes), and on
// a robot's camera between start and stop.
#include "ssosil_learning/policy/policy_session.h"

#include <algorithm>

#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

// --- lockstep ----------------------------------------------------------------------------------

void PolicySession::onSimStatus(const SimObservation& msg) {
  if (msg.episode != episode_) {
    // A new episode (the sim was reset): the frame stack starts again.
    episode_ = msg.episode;
    acted_in_episode_ = false;
    episode_done_ = false;
    answered_step_ = -1;
    if (runner_) runner_->resetEpisode();
    // A demo that waited for an episode the sim abandoned (reset before done) applies now,
    // before this episode's first action.
    applyPendingDemo();
    publishStatus();
  }
  const bool new_observation = static_cast<long>(msg.step) != last_step_ || !sim_status_;
  sim_status_ = msg;
  last_step_ = msg.step;
  if (new_observation) {
    awaiting_answer_ = false;
    if (sim_stuck_) {
      sim_stuck_ = false;
      port_.log(LogLevel::Info, "the sim answers again (episode " + std::to_string(msg.episode) +
                                    ", step " + std::to_string(msg.step) + ")");
      publishStatus();
    }
  }
  if (msg.done && !episode_done_) {
    episode_done_ = true;
    if (acted_in_episode_) {
      port_.log(LogLevel::Info, "episode " + std::to_string(msg.episode) + " done: task " +
                                    std::to_string(msg.task_id) + " '" + msg.task_name + "' seed " +
                                    std::to_string(msg.seed) + ": " +
                                    (msg.success ? "SUCCESS" : "FAILURE") + " after " +
                                    std::to_string(msg.step) + " steps");
      if (own_episode_ == msg.episode) onOwnEpisodeDone(msg);
    }
    applyPendingDemo();
    publishStatus();
  }
  maybeAct();
}

void PolicySession::onSimFrame(SimFrame frame) {
  frame_ = std::move(frame);
  maybeAct();
}

void PolicySession::maybeAct() {
  if (pacer_ || !frame_ || !sim_status_) return;
  const SimObservation& st = *sim_status_;
  // The image paired with the latest status (the step comes from the status).
  if (frame_->stamp_ns != st.stamp_ns || st.done || st.episode == 0) return;
  if (!runner_ || !runner_->conditioned()) {
    // Counted once per observation, so that a caller can tell it came and was not answered.
    if (unanswered_ != std::make_pair(st.episode, st.step)) {
      unanswered_ = {st.episode, st.step};
      ++observations_unanswered_;
      publishStatus();
    }
    return;
  }
  if (static_cast<long>(st.step) == answered_step_) return;
  if (st.env != runner_->env()) {
    logThrottled(LogLevel::Error, "other_env", 5.0,
                 "the sim runs '" + st.env + "', the checkpoint is for '" + runner_->env() +
                     "': not acting");
    return;
  }
  if (frame_->rgb.empty()) {
    logThrottled(LogLevel::Error, "not_rgb8", 5.0,
                 "sim image is not packed rgb8 (" + frame_->encoding + "): not acting");
    return;
  }
  const PolicyAction a = runner_->act(frame_->rgb.data(), frame_->width, frame_->height);
  if (!a) {
    last_error_ = a.error;
    logThrottled(LogLevel::Error, "act_failed", 5.0,
                 "cannot act on step " + std::to_string(st.step) + ": " + a.error);
    return;
  }
  port_.sendAction(st, a);
  answered_step_ = st.step;
  ++actions_;
  awaiting_answer_ = true;
  action_time_ = port_.now();
  if (!acted_in_episode_) {
    acted_in_episode_ = true;
    publishStatus();
  }
}

void PolicySession::startOwnEpisode() {
  if (options_.episodes == 0 || started_ >= options_.episodes || episodeRunning() || !runner_ ||
      !runner_->conditioned())
    return;
  // The previous own episode must have been seen to end (its status may still be on the
  // way after the reset call returned).
  if (own_episode_ != 0 && !(episode_ >= own_episode_ && episode_done_)) return;
  std::string waiting_for;
  if (!port_.resetReady(&waiting_for)) {
    logThrottled(LogLevel::Info, "reset_wait", 5.0, "waiting for " + waiting_for);
    return;
  }
  const int task = options_.task >= 0 ? options_.task : runner_->demo().task_id;
  if (task < 0) {
    logThrottled(LogLevel::Error, "no_task", 5.0, "the demo has no task id: set ~task");
    return;
  }
  const PolicySessionPort::ResetResult r = port_.reset(task, next_seed_);
  if (!r.ok) {
    logThrottled(LogLevel::Error, "reset_failed", 5.0,
                 "reset (task " + std::to_string(task) + ", seed " + std::to_string(next_seed_) +
                     ") failed: " + r.error);
    return;
  }
  ++started_;
  own_episode_ = r.episode;
  port_.log(LogLevel::Info, "episode " + std::to_string(own_episode_) + ": task " +
                                std::to_string(task) + " '" + r.task_name + "', seed " +
                                std::to_string(next_seed_) +
                                " (run it again with seed:=" + std::to_string(next_seed_) + ")");
  ++next_seed_;
}

void PolicySession::onOwnEpisodeDone(const SimObservation& st) {
  ++own_done_;
  own_successes_ += st.success ? 1 : 0;
  if (own_done_ >= options_.episodes) {
    port_.log(LogLevel::Info, std::to_string(own_successes_) + " of " + std::to_string(own_done_) +
                                  " episodes succeeded");
    if (options_.exit_when_done) finished_ = true;
  }
}

// --- camera mode -------------------------------------------------------------------------------

ServiceOutcome PolicySession::start() {
  ServiceOutcome res;
  if (!runner_ || !runner_->conditioned()) {
    res.message = !runner_ ? "no checkpoint loaded (call policy/load_checkpoint first)"
                           : "not conditioned on a demo (call policy/set_demo first)";
    port_.log(LogLevel::Warn, "start refused: " + res.message);
    return res;
  }
  res.success = true;
  if (pacer_->running()) {
    res.message = "already driving (episode " + std::to_string(episode_) + ")";
    return res;
  }
  runner_->resetEpisode();
  pacer_->start(port_.now());
  ++episode_;
  answered_step_ = -1;
  camera_used_ = true;
  res.message = "episode " + std::to_string(episode_) + ": acting on " +
                port_.subscribedCameraTopic() + ", commands " + port_.commandText();
  port_.log(LogLevel::Info, res.message);
  publishStatus();
  return res;
}

ServiceOutcome PolicySession::stop() {
  const bool was = pacer_->running();
  pacer_->stop();
  sendZero("stop");
  ServiceOutcome res;
  res.success = true;
  res.message = was ? "episode " + std::to_string(episode_) + " stopped after " +
                          std::to_string(answered_step_ + 1) + " actions; zero command sent"
                    : "not driving; zero command sent";
  port_.log(LogLevel::Info, res.message);
  applyPendingDemo();
  publishStatus();
  return res;
}

void PolicySession::onCameraFrame() {
  pacer_->onFrame(port_.now());
  camera_error_.clear();
}

void PolicySession::onCameraRefused(const std::string& why) {
  // Not a frame: refused, and counted by the pacer as no frame (lost frames stop the robot
  // after ~frame_timeout). Logged once per reason.
  if (camera_error_ == why) return;
  camera_error_ = why;
  last_error_ = why;
  port_.log(LogLevel::Error, "frame refused: " + why);
  publishStatus();
}

void PolicySession::sendZero(const char* why) {
  const auto seq = static_cast<std::uint32_t>(std::max(0L, answered_step_));
  if (!port_.sendZero(seq)) return;
  ++zero_commands_;
  port_.log(LogLevel::Debug, std::string("zero command (") + why + ")");
}

void PolicySession::stopRobot() {
  if (camera_used_) sendZero("shutdown");
}

void PolicySession::driveCamera() {
  const double now = port_.now();
  if (pacer_->framesLost(now)) {
    sendZero("frames lost");
    port_.log(LogLevel::Warn, "no frame on " + port_.subscribedCameraTopic() + " for " +
                                  formatFixed(options_.frame_timeout, 2) +
                                  " s while driving: zero command sent; acting again when "
                                  "frames come");
    publishStatus();
  }
  if (!pacer_->shouldAct(now)) return;
  const CameraFrameView f = port_.cameraFrame();
  ++answered_step_;
  const PolicyAction a = runner_->act(f.rgb, f.width, f.height);
  ++actions_;
  if (!a) {
    last_error_ = a.error;
    logThrottled(
        LogLevel::Error, "camera_act_failed", 5.0,
        "cannot act on " + port_.subscribedCameraTopic() + ": " + a.error + "; zero command sent");
    sendZero("act failed");
    return;
  }
  const bool sent = port_.sendCommand(a, static_cast<std::uint32_t>(answered_step_));
  pacer_->recordLatency(port_.now() - f.arrival);
  if (!sent) {
    ++zero_commands_;
    last_error_ = "action without a command (NaN, inf or an index without a move) for frame " +
                  std::to_string(answered_step_) + ": zero command sent instead";
    logThrottled(LogLevel::Error, "no_command", 1.0, last_error_);
  }
  if (!acted_in_episode_) {
    acted_in_episode_ = true;
    publishStatus();
  }
}

}  // namespace ssosil_learning
