#include "ssosil_learning/ros_glue/camera_input.h"

#include <chrono>
#include <cstring>
#include <stdexcept>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>
#include <opencv2/imgproc.hpp>

#include "ssosil_learning/data/compressed_frame.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

double steadyNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

CameraInput::CameraInput(ros::NodeHandle& nh, const std::string& topic,
                         const std::string& transport, std::function<void(bool ok)> on_frame)
    : it_(nh), on_frame_(std::move(on_frame)) {
  // A short queue: the node acts on the latest frame, the rest are dropped and counted.
  if (transport == "raw") {
    raw_sub_ = it_.subscribe(topic, 5, &CameraInput::onImage, this,
                             image_transport::TransportHints("raw"));
  } else if (transport == "compressed") {
    compressed_sub_ = nh.subscribe(topic + "/compressed", 5, &CameraInput::onCompressed, this);
  } else {
    throw std::invalid_argument("image_transport '" + transport +
                                "' is not known: raw or compressed");
  }
}

std::string CameraInput::topic() const {
  return compressed_sub_ ? compressed_sub_.getTopic() : raw_sub_.getTopic();
}

void CameraInput::refuse(const std::string& reason) {
  last_error_ = topic() + ": " + reason;
  on_frame_(false);
}

void CameraInput::onImage(const sensor_msgs::ImageConstPtr& msg) {
  namespace enc = sensor_msgs::image_encodings;
  const double arrival = steadyNow();
  // The model learnt from colour frames: a mono or depth image is refused, not converted.
  if (!enc::isColor(msg->encoding)) {
    refuse("encoding '" + msg->encoding +
           "' is no colour image (rgb8, bgr8, rgba8, bgra8; or the compressed transport)");
    return;
  }
  cv_bridge::CvImageConstPtr cv;
  try {
    cv = cv_bridge::toCvShare(msg, enc::RGB8);
  } catch (const cv_bridge::Exception& e) {
    refuse("cannot convert '" + msg->encoding + "' to rgb8: " + e.what());
    return;
  }
  if (keep(*cv, msg->header, arrival)) on_frame_(true);
}

void CameraInput::onCompressed(const sensor_msgs::CompressedImageConstPtr& msg) {
  const double arrival = steadyNow();
  cv_bridge::CvImage cv(msg->header, sensor_msgs::image_encodings::RGB8);
  try {
    cv::cvtColor(decodeCompressedFrame(msg->data.data(), msg->data.size()), cv.image,
                 cv::COLOR_BGR2RGB);
  } catch (const DataError& e) {
    refuse("cannot decode a '" + msg->format + "' compressed frame of " +
           std::to_string(msg->data.size()) + " bytes: it " + e.what());
    return;
  }
  if (keep(cv, msg->header, arrival)) on_frame_(true);
}

bool CameraInput::keep(const cv_bridge::CvImage& cv, const std_msgs::Header& header,
                       double arrival) {
  const int w = cv.image.cols, h = cv.image.rows;
  if (w != h || w == 0) {
    refuse(std::to_string(w) + "x" + std::to_string(h) +
           " frames: the model takes square frames (any size, resized as in training); crop "
           "or resize the camera to a square");
    return false;
  }
  latest_.header = header;
  latest_.arrival = arrival;
  latest_.width = w;
  latest_.height = h;
  const std::size_t row = static_cast<std::size_t>(w) * 3;
  latest_.rgb.resize(row * h);
  for (int y = 0; y < h; ++y) std::memcpy(latest_.rgb.data() + row * y, cv.image.ptr(y), row);
  last_error_.clear();
  return true;
}

}  // namespace ssosil_learning
