#pragma once
// A robot's camera as the policy node reads it: any sensor_msgs/Image topic through
// image_transport (raw or compressed), each frame converted to packed rgb8 with cv_bridge.
// Only the latest frame is kept: frames the policy did not act on are dropped (counted by
// the CameraPacer), never queued.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>

namespace ssosil_learning {

struct CameraFrame {
  std_msgs::Header header;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
};

class CameraInput {
 public:
  // `on_frame(ok)` runs after each message: ok with the frame in latest(), or not (the
  // reason in lastError(): an encoding cv_bridge cannot make rgb8, not square).
  CameraInput(ros::NodeHandle& nh, const std::string& topic, const std::string& transport,
              std::function<void(bool ok)> on_frame);

  const CameraFrame& latest() const { return latest_; }
  const std::string& lastError() const { return last_error_; }
  std::string topic() const { return sub_.getTopic(); }

 private:
  void onImage(const sensor_msgs::ImageConstPtr& msg);

  image_transport::ImageTransport it_;
  image_transport::Subscriber sub_;
  std::function<void(bool)> on_frame_;
  CameraFrame latest_;
  std::string last_error_;
};

}  // namespace ssosil_learning
