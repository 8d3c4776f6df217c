#pragma once
// The sim as teleop_node drives it: its reset service, its statuses and the action topic,
// in lockstep (each action answers the observation of a status).

#include <functional>
#include <string>

#include <ros/ros.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/reset_client.h>

#include "ssosil_sim/teleop_session.h"

namespace ssosil_sim {

class TeleopSim {
 public:
  using StatusCallback = std::function<void(const ssosil_msgs::EpisodeStatus&)>;
  // The sim's names resolve in `sim` (<sim_ns>).
  TeleopSim(const ros::NodeHandle& sim, StatusCallback on_status);

  // Waits up to 30 s for the reset service (and, if asked, the recorder's ready message);
  // throws ConfigError when either does not come or the sim runs another env than `env`.
  void waitUntilReady(const std::string& env, bool wait_for_recorder);
  // False with *error when the sim refused or did not answer.
  bool reset(int task_id, std::uint32_t seed, ssosil_msgs::Reset::Response* response,
             std::string* error);
  // Whether the sim subscribes to the actions: one sent before would be lost, and the
  // lockstep episode would stall.
  bool connected() const { return action_pub_.getNumSubscribers() > 0; }
  void send(const teleop::TeleopSession::Answer& answer);
  ros::NodeHandle& handle() { return sim_; }

 private:
  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& msg) { on_status_(*msg); }

  ros::NodeHandle sim_;
  StatusCallback on_status_;
  ros::Publisher action_pub_;
  ros::Subscriber status_sub_;
  ssosil_msgs::ResetClient reset_;
};

}  // namespace ssosil_sim
