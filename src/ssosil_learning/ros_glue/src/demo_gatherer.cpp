#include "ssosil_learning/ros_glue/demo_gatherer.h"

#include <utility>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>
#include <opencv2/imgproc.hpp>

#include "ssosil_learning/data/compressed_frame.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

// Colour encodings taken (cv_bridge converts them to rgb8); grey, depth, Bayer or YUV
// frames are refused rather than turned into colour the model never saw.
bool isColourEncoding(const std::string& e) {
  namespace enc = sensor_msgs::image_encodings;
  return e == enc::RGB8 || e == enc::BGR8 || e == enc::RGBA8 || e == enc::BGRA8;
}

}  // namespace

DemoGatherer::DemoGatherer(std::string source, double gap_seconds, double complete_timeout)
    : source_(std::move(source)), gap_seconds_(gap_seconds), complete_timeout_(complete_timeout) {
  restart();
}

void DemoGatherer::restart() {
  demo_ = RecordedDemo();
  demo_.source = source_;
  error_.clear();
  last_stamp_ = ros::Time();
  info_pending_ = false;
}

DemoGatherer::Outcome DemoGatherer::take() {
  Outcome out;
  out.demo = std::move(demo_);
  out.error = error_;
  restart();
  return out;
}

std::optional<DemoGatherer::Outcome> DemoGatherer::addImage(const sensor_msgs::Image& msg,
                                                            double wall_now) {
  const std::string at = "frame " + std::to_string(demo_.num_frames) + " of " + source_;
  if (!isColourEncoding(msg.encoding))
    return addFrame(nullptr, static_cast<int>(msg.width), static_cast<int>(msg.height),
                    msg.header.stamp,
                    at + " has encoding '" + msg.encoding +
                        "', expected a colour image (rgb8, bgr8, rgba8 or bgra8)",
                    wall_now);
  cv_bridge::CvImageConstPtr rgb;
  std::string error;
  try {
    rgb = cv_bridge::toCvCopy(msg, sensor_msgs::image_encodings::RGB8);
  } catch (const std::exception& e) {  // cv_bridge::Exception, cv::Exception: bad step or size
    error = at + " (" + std::to_string(msg.width) + "x" + std::to_string(msg.height) + " " +
            msg.encoding + ", step " + std::to_string(msg.step) + ", " +
            std::to_string(msg.data.size()) + " bytes) cannot be read: " + e.what();
  }
  if (!error.empty() || rgb->image.empty() || !rgb->image.isContinuous())
    return addFrame(nullptr, static_cast<int>(msg.width), static_cast<int>(msg.height),
                    msg.header.stamp, error.empty() ? at + " is empty" : error, wall_now);
  return addFrame(rgb->image.data, rgb->image.cols, rgb->image.rows, msg.header.stamp, "",
                  wall_now);
}

std::optional<DemoGatherer::Outcome> DemoGatherer::addCompressedImage(
    const sensor_msgs::CompressedImage& msg, double wall_now) {
  cv::Mat bgr;
  try {
    bgr = decodeCompressedFrame(msg.data.data(), msg.data.size());
  } catch (const DataError& e) {
    return addFrame(nullptr, 0, 0, msg.header.stamp,
                    "frame " + std::to_string(demo_.num_frames) + " of " + source_ + " (" +
                        msg.format + ") " + e.what(),
                    wall_now);
  }
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return addFrame(rgb.data, rgb.cols, rgb.rows, msg.header.stamp, "", wall_now);
}

std::optional<DemoGatherer::Outcome> DemoGatherer::addFrame(const std::uint8_t* rgb, int w, int h,
                                                            const ros::Time& stamp,
                                                            const std::string& error,
                                                            double wall_now) {
  if (demo_.num_frames > 0 && !info_pending_ &&
      (stamp < last_stamp_ || (rgb && (w != demo_.width || h != demo_.height)) ||
       wall_now - last_frame_wall_ > gap_seconds_))
    restart();
  if (demo_.num_frames == 0) {
    demo_.width = w;
    demo_.height = h;
  }
  last_stamp_ = stamp;
  last_frame_wall_ = wall_now;
  if (error_.empty() && !error.empty()) error_ = error;
  if (error_.empty() && (w != demo_.width || h != demo_.height))
    error_ =
        "frame " + std::to_string(demo_.num_frames) + " of " + source_ + " changes the image size";
  if (error_.empty() && rgb)
    demo_.frames.insert(demo_.frames.end(), rgb, rgb + static_cast<std::size_t>(w) * h * 3);
  ++demo_.num_frames;
  if (info_pending_ && demo_.num_frames >= demo_.expected_frames) return take();
  return std::nullopt;
}

std::optional<DemoGatherer::Outcome> DemoGatherer::addInfo(const ssosil_msgs::EpisodeInfo& msg,
                                                           double wall_now) {
  // A latched info delivered again without frames (a late subscriber) is no demo.
  if (demo_.num_frames == 0) return std::nullopt;
  demo_.env = msg.env;
  demo_.task_id = msg.task_id;
  demo_.task_name = msg.task_name;
  demo_.seed = msg.seed;
  demo_.expected_frames = static_cast<int>(msg.steps) + 1;
  if (error_.empty() && (msg.image_width != static_cast<std::uint32_t>(demo_.width) ||
                         msg.image_height != static_cast<std::uint32_t>(demo_.height)))
    error_ = "episode info of " + source_ + " says " + std::to_string(msg.image_width) + "x" +
             std::to_string(msg.image_height) + " images, the frames are " +
             std::to_string(demo_.width) + "x" + std::to_string(demo_.height);
  info_pending_ = true;
  info_wall_ = wall_now;
  if (demo_.num_frames >= demo_.expected_frames) return take();
  return std::nullopt;
}

std::optional<DemoGatherer::Outcome> DemoGatherer::poll(double wall_now) {
  if (info_pending_ && wall_now - info_wall_ > complete_timeout_) return take();
  if (!info_pending_ && demo_.num_frames > 0 && wall_now - last_frame_wall_ > gap_seconds_)
    return take();
  return std::nullopt;
}

std::optional<DemoGatherer::Outcome> DemoGatherer::finish() {
  if (demo_.num_frames == 0) return std::nullopt;
  return take();
}

}  // namespace ssosil_learning
