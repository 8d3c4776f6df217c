#include "ros_glue/key_source.h"

#include <stdexcept>
#include <utility>

namespace ssosil_sim {

KeySource::KeySource(ros::NodeHandle& nh, const std::string& source,
                     std::function<void(teleop::Key)> on_key)
    : on_key_(std::move(on_key)) {
  if (source == "topic") {
    sub_ = nh.subscribe("teleop/keys", 100, &KeySource::onText, this);
    return;
  }
  input_ = teleop::TerminalInput::open(source);
  ROS_INFO("teleop: reading keys from %s", input_->description().c_str());
  timer_ = nh.createWallTimer(ros::WallDuration(0.01), &KeySource::onTimer, this);
}

void KeySource::onText(const std_msgs::String::ConstPtr& msg) {
  try {
    for (teleop::Key key : teleop::parseKeyText(msg->data)) on_key_(key);
  } catch (const std::invalid_argument& e) {
    ROS_ERROR("teleop: message '%s' on %s ignored: %s", msg->data.c_str(), sub_.getTopic().c_str(),
              e.what());
  }
}

void KeySource::onTimer(const ros::WallTimerEvent&) {
  std::string bytes;
  const bool open = input_->readAvailable(&bytes);
  for (teleop::Key key : decoder_.feed(bytes)) on_key_(key);
  if (!open) {
    ROS_WARN("teleop: %s ended; no more keys (Ctrl-C quits)", input_->description().c_str());
    timer_.stop();
  }
}

}  // namespace ssosil_sim
