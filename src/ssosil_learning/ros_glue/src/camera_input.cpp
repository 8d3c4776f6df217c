#include "ssosil_learning/ros_glue/camera_input.h"

#include <cstring>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

namespace ssosil_learning {

CameraInput::CameraInput(ros::NodeHandle& nh, const std::string& topic,
                         const std::string& transport, std::function<void(bool ok)> on_frame)
    : it_(nh), on_frame_(std::move(on_frame)) {
  // A short queue: the node acts on the latest frame, the rest are dropped and counted.
  sub_ = it_.subscribe(topic, 5, &CameraInput::onImage, this,
                       image_transport::TransportHints(transport));
}

void CameraInput::onImage(const sensor_msgs::ImageConstPtr& msg) {
  namespace enc = sensor_msgs::image_encodings;
  const std::string where = sub_.getTopic() + ": ";
  // The model learnt from colour frames: a mono or depth image is refused, not converted.
  if (!enc::isColor(msg->encoding)) {
    last_error_ = where + "encoding '" + msg->encoding +
                  "' is no colour image (rgb8, bgr8, rgba8, bgra8; or a compressed transport)";
    on_frame_(false);
    return;
  }
  if (msg->width != msg->height || msg->width == 0) {
    last_error_ = where + std::to_string(msg->width) + "x" + std::to_string(msg->height) +
                  " frames: the model takes square frames (any size, resized as in "
                  "training); crop or resize the camera to a square";
    on_frame_(false);
    return;
  }
  cv_bridge::CvImageConstPtr cv;
  try {
    cv = cv_bridge::toCvShare(msg, enc::RGB8);
  } catch (const cv_bridge::Exception& e) {
    last_error_ = where + "cannot convert '" + msg->encoding + "' to rgb8: " + e.what();
    on_frame_(false);
    return;
  }
  latest_.header = msg->header;
  latest_.width = cv->image.cols;
  latest_.height = cv->image.rows;
  const std::size_t row = static_cast<std::size_t>(latest_.width) * 3;
  latest_.rgb.resize(row * latest_.height);
  for (int y = 0; y < latest_.height; ++y)
    std::memcpy(latest_.rgb.data() + row * y, cv->image.ptr(y), row);
  last_error_.clear();
  on_frame_(true);
}

}  // namespace ssosil_learning
