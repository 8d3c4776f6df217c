#pragma once
// The policy's actions as a robot's commands: ssosil_msgs/Action, or, by a robot file,
// geometry_msgs/Twist, geometry_msgs/TwistStamped or std_msgs/Float64MultiArray.

#include <optional>
#include <string>

#include <ros/ros.h>
#include <std_msgs/Header.h>

#include "ssosil_learning/data/robot_config.h"
#include "ssosil_learning/policy/policy_runner.h"

namespace ssosil_learning {

class CommandPublisher {
 public:
  // With a mapping: its type on its topic (relative names resolve in `nh`); without:
  // ssosil_msgs/Action on `action_topic`, of the checkpoint's action type.
  CommandPublisher(ros::NodeHandle& nh, const std::optional<CommandMapping>& mapping,
                   const std::string& action_topic, bool discrete_actions, int action_dim);

  // Publishes the command for `action`. An action with no command (NaN/inf, an index
  // without a move) is never sent: the zero command goes instead and false is returned.
  bool publish(const PolicyAction& action, const std_msgs::Header& header);
  // All zeros (Action: zero force or the no-op move).
  void publishZero(const std_msgs::Header& header);

  std::string topic() const { return pub_.getTopic(); }
  std::string typeName() const;
  std::uint32_t numSubscribers() const { return pub_.getNumSubscribers(); }

 private:
  void publishValues(const std::vector<double>& values, const std_msgs::Header& header);

  std::optional<CommandMapping> mapping_;
  bool discrete_;
  int action_dim_;
  ros::Publisher pub_;
};

}  // namespace ssosil_learning
