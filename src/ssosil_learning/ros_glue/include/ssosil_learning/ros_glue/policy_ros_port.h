#pragma once
// PolicySession's port on ROS: policy/status, the sim's topics and reset service (lockstep),
// the robot's camera and command topic (camera mode). connect() subscribes the sim's or the
// camera's topics and hands what comes to the session.

#include <memory>
#include <string>

#include <ros/ros.h>
#include <ssosil_msgs/reset_client.h>

#include "ssosil_learning/policy/policy_session.h"
#include "ssosil_learning/ros_glue/camera_input.h"
#include "ssosil_learning/ros_glue/command_publisher.h"
#include "ssosil_learning/ros_glue/sim_client.h"

namespace ssosil_learning {

class PolicyRosPort : public PolicySessionPort {
 public:
  // Advertises policy/status in `nh`; the sim's names resolve in `nh`/options.sim_ns.
  PolicyRosPort(ros::NodeHandle& nh, PolicyNodeOptions options);
  // Lockstep: <sim_ns>/image and /status (and /reset with ~episodes); camera mode: the
  // session's camera topic and, with a checkpoint, its command publisher.
  void connect(PolicySession& session);
  // What this node acts on, for its start-up line.
  std::string actingOn() const;

  double now() override;
  void log(LogLevel level, const std::string& text) override;
  void publishStatus(const PolicySessionStatus& status) override;
  void sendAction(const SimObservation& observation, const PolicyAction& action) override;
  void resendAction() override;
  bool resetReady(std::string* waiting_for) override;
  ResetResult reset(int task_id, std::uint32_t seed) override;
  CameraFrameView cameraFrame() override;
  std::string subscribedCameraTopic() const override { return camera_->topic(); }
  void commandsFor(const PolicyRunner& runner) override;
  std::string commandText() const override;
  bool sendCommand(const PolicyAction& action, std::uint32_t seq) override;
  bool sendZero(std::uint32_t seq) override;

 private:
  std_msgs::Header commandHeader(std::uint32_t seq) const;

  ros::NodeHandle nh_;
  ros::NodeHandle sim_nh_;
  PolicyNodeOptions options_;
  const PolicySession* session_ = nullptr;
  ros::Publisher status_pub_;
  std::unique_ptr<SimClient> sim_;
  ssosil_msgs::Action::ConstPtr last_action_;
  ssosil_msgs::ResetClient reset_;
  std::unique_ptr<CameraInput> camera_;
  std::unique_ptr<CommandPublisher> commands_;
  bool commands_discrete_ = false;
  int commands_dim_ = 0;
};

}  // namespace ssosil_learning
