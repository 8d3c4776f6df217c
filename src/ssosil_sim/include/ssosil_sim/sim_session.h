#pragma once
// One environment as sim_node serves it, without ROS: episodes (reset by task id or name),
// actions checked and applied in lockstep (each must answer the current observation) or
// free running (the latest action, or a zero one, at every tick), rejections and clamps
// counted, and the observation's stamp: simulated time that only moves forward (across
// resets too), or the wall clock when free running without /use_sim_time. The node
// publishes what the port is told.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "ssosil_sim/env.h"

namespace ssosil_sim {

// What the status of the current episode reports.
struct SimStatus {
  std::uint64_t stamp_ns = 0;
  std::string env;
  std::uint64_t episode = 0;
  int task_id = -1;
  std::string task_name;
  std::uint32_t seed = 0;
  std::uint32_t step = 0;
  std::uint32_t max_steps = 0;
  std::uint32_t success_hold_steps = 0;
  float success_radius = 0.0f;
  bool done = false;
  bool success = false;
  std::uint32_t rejected_actions = 0;
  std::uint32_t clamped_actions = 0;
};

class SimPort {
 public:
  virtual ~SimPort() = default;
  // The env's observation after a reset or a step (state, image, tf, then status), every
  // message stamped `stamp_ns`.
  virtual void publishObservation(Env& env, const SimStatus& status) = 0;
  // The action as applied (clamped values as clamped) to observation `step`.
  virtual void publishApplied(const Action& action, std::uint32_t step, std::uint64_t stamp_ns) = 0;
  // The status again, after a rejected action.
  virtual void publishStatus(const SimStatus& status) = 0;
  virtual void publishClock(std::uint64_t sim_time_ns) = 0;
  virtual std::uint64_t wallNowNs() = 0;
  virtual void warnThrottled(const std::string& text) = 0;  // at most once a second
};

struct ResetOutcome {
  bool success = false;
  std::string message;
  std::uint64_t episode = 0;
  std::string task_name;
};

class SimSession {
 public:
  // `lockstep` false: free running (tick()). With `use_sim_time` the clock is published.
  SimSession(std::unique_ptr<Env> env, bool lockstep, bool use_sim_time, SimPort& port);

  const Env& env() const { return *env_; }
  // Publishes the first clock (with use_sim_time).
  void start();
  // By name when `task_name` is not empty, else by id; refused (success false) for an
  // unknown task.
  ResetOutcome reset(int task_id, const std::string& task_name, std::uint32_t seed);
  // An action message: its action (or why it could not be read), the observation it
  // answers and its stamp.
  void onAction(const std::optional<Action>& action, const std::string& read_error,
                std::uint32_t observation_seq, std::uint64_t stamp_ns);
  // Free running: one step with the latest action.
  void tick();
  SimStatus status() const;

 private:
  void apply(const Action& action, std::uint64_t observation_stamp_ns);
  void reject(const std::string& why);
  void advanceClock();
  void publishObservation();

  std::unique_ptr<Env> env_;
  bool lockstep_;
  bool use_sim_time_;
  SimPort& port_;
  std::uint64_t sim_time_ns_ = 1000000000;  // rosbag needs stamps >= ros::TIME_MIN
  std::uint64_t stamp_ns_ = 0;
  std::uint64_t episode_ = 0;
  std::uint32_t seed_ = 0;
  std::string task_name_;
  std::uint32_t rejected_ = 0;
  std::uint32_t clamped_ = 0;
  std::optional<Action> latest_action_;
};

}  // namespace ssosil_sim
