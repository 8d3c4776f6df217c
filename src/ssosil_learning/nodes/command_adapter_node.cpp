// command_adapter_node: translates between ssosil_msgs/Action and a robot's commands by a
// robot file, so the sim can stand in for a robot (it takes the robot's commands) and the
// scripted expert can stand in for a teleoperator (it sends them).
//
//   ~robot        robot file (its command type, topic and mapping)
//   ~direction    to_action: subscribes the robot file's command topic, publishes
//                 ssosil_msgs/Action on ~action_topic (the sim's action input);
//                 to_command: subscribes ~action_topic, publishes the robot's commands
//   ~action_topic (default sim/action)
//
// A command that stands for no action (beyond a scale, NaN, none of the moves) or an action
// that has no command is dropped with an error, never passed on.
#include <memory>
#include <optional>
#include <string>

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>
#include <ssosil_msgs/Action.h>
#include <std_msgs/Float64MultiArray.h>

#include "ssosil_learning/data/robot_config.h"
#include "ssosil_learning/policy/policy_runner.h"
#include "ssosil_learning/ros_glue/command_publisher.h"
#include "ssosil_learning/ros_glue/policy_params.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

class CommandAdapter {
 public:
  CommandAdapter(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    std::string robot_file, base_dir, direction;
    pnh.param<std::string>("base_dir", base_dir, "");
    pnh.param<std::string>("robot", robot_file, "");
    pnh.param<std::string>("direction", direction, "to_action");
    pnh.param<std::string>("action_topic", action_topic_, "sim/action");
    if (robot_file.empty()) throw ConfigError("~robot (a robot file) is required");
    robot_ = loadRobotConfig(resolvePath(base_dir, robot_file));
    const CommandMapping& m = robot_.command;
    if (direction == "to_action") {
      action_pub_ = nh.advertise<ssosil_msgs::Action>(action_topic_, 10);
      if (m.type == CommandType::Twist)
        sub_ = nh.subscribe<geometry_msgs::Twist>(
            m.topic, 10, [this](const geometry_msgs::Twist::ConstPtr& t) { onCommand(slots(*t)); });
      else if (m.type == CommandType::TwistStamped)
        sub_ = nh.subscribe<geometry_msgs::TwistStamped>(
            m.topic, 10,
            [this](const geometry_msgs::TwistStamped::ConstPtr& t) { onCommand(slots(t->twist)); });
      else
        sub_ = nh.subscribe<std_msgs::Float64MultiArray>(
            m.topic, 10,
            [this](const std_msgs::Float64MultiArray::ConstPtr& a) { onCommand(a->data); });
      ROS_INFO("command_adapter: %s on %s -> ssosil_msgs/Action on %s (%s)", m.type_name.c_str(),
               sub_.getTopic().c_str(), action_pub_.getTopic().c_str(), robot_.file.c_str());
    } else if (direction == "to_command") {
      commands_ = std::make_unique<CommandPublisher>(nh, m, "", m.discrete(), m.actionDim());
      sub_ = nh.subscribe(action_topic_, 10, &CommandAdapter::onAction, this,
                          ros::TransportHints().tcpNoDelay());
      ROS_INFO("command_adapter: ssosil_msgs/Action on %s -> %s on %s (%s)",
               sub_.getTopic().c_str(), m.type_name.c_str(), commands_->topic().c_str(),
               robot_.file.c_str());
    } else {
      throw ConfigError("~direction must be to_action or to_command, not '" + direction + "'");
    }
  }

 private:
  static std::vector<double> slots(const geometry_msgs::Twist& t) {
    return {t.linear.x, t.linear.y, t.linear.z, t.angular.x, t.angular.y, t.angular.z};
  }

  void onCommand(const std::vector<double>& command) {
    std::string error;
    const auto action = robot_.command.toAction(command, &error);
    if (!action) {
      ROS_ERROR_THROTTLE(1.0, "command_adapter: command on %s dropped: %s", sub_.getTopic().c_str(),
                         error.c_str());
      return;
    }
    ssosil_msgs::Action msg;
    msg.header.stamp = ros::Time::now();
    if (robot_.command.discrete()) {
      msg.type = ssosil_msgs::Action::TYPE_DISCRETE;
      msg.discrete = static_cast<int>((*action)[0]);
    } else {
      msg.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
      msg.continuous = *action;
    }
    action_pub_.publish(msg);
  }

  void onAction(const ssosil_msgs::Action::ConstPtr& msg) {
    PolicyAction a;
    a.ok = true;
    a.discrete = msg->type == ssosil_msgs::Action::TYPE_DISCRETE;
    a.continuous = msg->continuous;
    a.index = msg->discrete;
    if (a.discrete != robot_.command.discrete() ||
        (!a.discrete && static_cast<int>(a.continuous.size()) != robot_.command.actionDim())) {
      ROS_ERROR_THROTTLE(1.0,
                         "command_adapter: action on %s dropped: it does not fit the robot file",
                         sub_.getTopic().c_str());
      return;
    }
    if (!commands_->publish(a, msg->header))
      ROS_ERROR_THROTTLE(1.0,
                         "command_adapter: action without a command (NaN or no such move): "
                         "zero command sent");
  }

  RobotConfig robot_;
  std::string action_topic_;
  ros::Subscriber sub_;
  ros::Publisher action_pub_;
  std::unique_ptr<CommandPublisher> commands_;
};

}  // namespace ssosil_learning

int main(int argc, char** argv) {
  ros::init(argc, argv, "command_adapter_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_learning::CommandAdapter adapter(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("command_adapter_node: %s", e.what());
    return 1;
  }
  return 0;
}
