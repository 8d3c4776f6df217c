#pragma once
// Where teleop_node's keys come from: the `teleop/keys` topic (std_msgs/String, key names,
// for tests and remote keyboards) or a terminal (TerminalInput, polled every 10 ms).

#include <functional>
#include <memory>
#include <string>

#include <ros/ros.h>
#include <std_msgs/String.h>

#include "ssosil_sim/teleop_keys.h"
#include "teleop/terminal_input.h"

namespace ssosil_sim {

class KeySource {
 public:
  // `source`: "topic", "tty" or "stdin" (TerminalInput::open). Throws std::runtime_error
  // when the terminal cannot be opened.
  KeySource(ros::NodeHandle& nh, const std::string& source,
            std::function<void(teleop::Key)> on_key);

 private:
  void onText(const std_msgs::String::ConstPtr& msg);
  void onTimer(const ros::WallTimerEvent&);

  std::function<void(teleop::Key)> on_key_;
  ros::Subscriber sub_;
  std::unique_ptr<teleop::TerminalInput> input_;
  teleop::KeyDecoder decoder_;
  ros::WallTimer timer_;
};

}  // namespace ssosil_sim
