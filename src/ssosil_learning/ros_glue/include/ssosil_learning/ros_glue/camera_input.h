#pragma once
// A robot's camera as the policy node reads it: a sensor_msgs/Image topic (transport
// "raw", through image_transport) or its <topic>/compressed sensor_msgs/CompressedImage
// (transport "compressed", decoded here: Debian carries no compressed image_transport
// plugin), each frame converted to packed rgb8 with cv_bridge. Only the latest frame is
// kept: frames the policy did not act on are dropped (counted by the CameraPacer), never
// queued.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <std_msgs/Header.h>

namespace cv_bridge {
class CvImage;
}

namespace ssosil_learning {

struct CameraFrame {
  std_msgs::Header header;
  double arrival = 0.0;  // s on the steady clock: when its message reached the callback
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3
};

class CameraInput {
 public:
  // `on_frame(ok)` runs after each message: ok with the frame in latest(), or not (the
  // reason in lastError(): an encoding cv_bridge cannot make rgb8, not square, undecodable).
  // Throws std::invalid_argument for a transport other than raw or compressed.
  CameraInput(ros::NodeHandle& nh, const std::string& topic, const std::string& transport,
              std::function<void(bool ok)> on_frame);

  const CameraFrame& latest() const { return latest_; }
  const std::string& lastError() const { return last_error_; }
  std::string topic() const;

 private:
  void onImage(const sensor_msgs::ImageConstPtr& msg);
  void onCompressed(const sensor_msgs::CompressedImageConstPtr& msg);
  // Keeps a converted rgb8 frame if it is square; false with last_error_ otherwise.
  bool keep(const cv_bridge::CvImage& cv, const std_msgs::Header& header, double arrival);
  void refuse(const std::string& reason);

  image_transport::ImageTransport it_;
  image_transport::Subscriber raw_sub_;
  ros::Subscriber compressed_sub_;
  std::function<void(bool)> on_frame_;
  CameraFrame latest_;
  std::string last_error_;
};

}  // namespace ssosil_learning
