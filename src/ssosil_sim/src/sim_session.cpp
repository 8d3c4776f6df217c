#include "ssosil_sim/sim_session.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {

SimSession::SimSession(std::unique_ptr<Env> env, bool lockstep, bool use_sim_time, SimPort& port)
    : env_(std::move(env)), lockstep_(lockstep), use_sim_time_(use_sim_time), port_(port) {}

void SimSession::start() {
  if (use_sim_time_) port_.publishClock(sim_time_ns_);
}

ResetOutcome SimSession::reset(int task_id, const std::string& task_name, std::uint32_t seed) {
  ResetOutcome res;
  if (!task_name.empty()) {
    task_id = -1;
    for (int t = 0; t < env_->numTasks() && task_id < 0; ++t)
      if (env_->taskName(t) == task_name) task_id = t;
    if (task_id < 0) {
      res.message = "unknown task '" + task_name + "' (the names are in ~task_names)";
      res.episode = episode_;
      return res;
    }
  }
  try {
    const std::string name = env_->taskName(task_id);
    env_->reset(task_id, seed);
    task_name_ = name;
  } catch (const SimError& e) {
    res.message = e.what();
    res.episode = episode_;
    return res;
  }
  ++episode_;
  seed_ = seed;
  latest_action_.reset();
  advanceClock();
  publishObservation();
  res.success = true;
  res.message = "episode " + std::to_string(episode_) + ": " + task_name_;
  res.episode = episode_;
  res.task_name = task_name_;
  return res;
}

void SimSession::onAction(const std::optional<Action>& action, const std::string& read_error,
                          std::uint32_t observation_seq, std::uint64_t stamp_ns) {
  if (episode_ == 0 || env_->done()) return reject("no episode running (call reset first)");
  if (!action) return reject(read_error);
  if (!lockstep_) {
    latest_action_ = action;  // applied at the next tick
    return;
  }
  const auto step = static_cast<std::uint32_t>(env_->state().step);
  if (observation_seq != step)
    return reject("stale action for observation " + std::to_string(observation_seq) +
                  ", current is " + std::to_string(step));
  apply(*action, stamp_ns);
}

void SimSession::tick() {
  if (episode_ == 0 || env_->done()) return;
  const Action action = latest_action_ ? *latest_action_
                        : env_->actionType() == ActionType::Continuous
                            ? Action::makeContinuous(0.f, 0.f)
                            : Action::makeDiscrete(0);
  apply(action, stamp_ns_);
}

void SimSession::apply(const Action& action, std::uint64_t observation_stamp_ns) {
  const auto step = static_cast<std::uint32_t>(env_->state().step);
  const ActionCheck check = env_->step(action);
  if (check == ActionCheck::Rejected)
    return reject("invalid action for " + env_->name() +
                  " (wrong type or dimension, NaN/inf, or index out of range)");
  Action applied = action;
  if (check == ActionCheck::Clamped) {
    ++clamped_;
    port_.warnThrottled("action out of [-1, 1] clamped (" + std::to_string(clamped_) + " so far)");
    for (float& v : applied.continuous) v = std::max(-1.f, std::min(1.f, v));
  }
  port_.publishApplied(applied, step, observation_stamp_ns);
  advanceClock();
  publishObservation();
}

void SimSession::reject(const std::string& why) {
  ++rejected_;
  port_.warnThrottled("action rejected: " + why + " (" + std::to_string(rejected_) +
                      " rejected so far)");
  if (episode_ > 0) port_.publishStatus(status());
}

void SimSession::advanceClock() {
  // Sim time only moves forward, across resets too, so tf and controllers never see time
  // jump back.
  sim_time_ns_ += static_cast<std::uint64_t>(std::llround(env_->stepSeconds() * 1e9));
  if (use_sim_time_) port_.publishClock(sim_time_ns_);
}

void SimSession::publishObservation() {
  // Every message of one observation carries the same, unique stamp. In lockstep the
  // simulated time is the observation's time with or without /use_sim_time, so stamps do
  // not depend on how fast the clients answer (parallel collection has no shared /clock).
  stamp_ns_ = use_sim_time_ || lockstep_ ? sim_time_ns_ : port_.wallNowNs();
  port_.publishObservation(*env_, status());
}

SimStatus SimSession::status() const {
  const EnvState state = env_->state();
  SimStatus s;
  s.stamp_ns = stamp_ns_;
  s.env = env_->name();
  s.episode = episode_;
  s.task_id = state.task_id;
  s.task_name = task_name_;
  s.seed = seed_;
  s.step = static_cast<std::uint32_t>(state.step);
  s.max_steps = static_cast<std::uint32_t>(env_->maxSteps());
  s.success_hold_steps = static_cast<std::uint32_t>(env_->successHoldSteps());
  s.success_radius = static_cast<float>(env_->successRadius());
  s.done = state.done;
  s.success = state.success;
  s.rejected_actions = rejected_;
  s.clamped_actions = clamped_;
  return s;
}

}  // namespace ssosil_sim
