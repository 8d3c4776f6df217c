#include "ros_glue/demo_gatherer.h"

#include <utility>

namespace ssosil_learning {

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

DemoGatherer::Outcome DemoGatherer::finish() {
  Outcome out;
  out.demo = std::move(demo_);
  out.error = error_;
  restart();
  return out;
}

std::optional<DemoGatherer::Outcome> DemoGatherer::addImage(const sensor_msgs::Image& msg,
                                                            double wall_now) {
  const int w = static_cast<int>(msg.width);
  const int h = static_cast<int>(msg.height);
  if (demo_.num_frames > 0 && !info_pending_ &&
      (msg.header.stamp < last_stamp_ || wall_now - last_frame_wall_ > gap_seconds_ ||
       w != demo_.width || h != demo_.height))
    restart();
  if (demo_.num_frames == 0) {
    demo_.width = w;
    demo_.height = h;
  }
  last_stamp_ = msg.header.stamp;
  last_frame_wall_ = wall_now;
  const std::size_t fb = static_cast<std::size_t>(w) * h * 3;
  if (error_.empty()) {
    if (msg.encoding != "rgb8") {
      error_ = "frame " + std::to_string(demo_.num_frames) + " of " + source_ + " has encoding '" +
               msg.encoding + "', expected rgb8";
    } else if (w != demo_.width || h != demo_.height) {
      error_ = "frame " + std::to_string(demo_.num_frames) + " of " + source_ +
               " changes the image size";
    } else if (w <= 0 || h <= 0 || msg.step != msg.width * 3 || msg.data.size() != fb) {
      error_ = "frame " + std::to_string(demo_.num_frames) + " of " + source_ + " has step " +
               std::to_string(msg.step) + " and " + std::to_string(msg.data.size()) +
               " bytes for " + std::to_string(w) + "x" + std::to_string(h) + " rgb8";
    }
  }
  if (error_.empty()) demo_.frames.insert(demo_.frames.end(), msg.data.begin(), msg.data.end());
  ++demo_.num_frames;
  if (info_pending_ && demo_.num_frames >= demo_.expected_frames) return finish();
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
  if (demo_.num_frames >= demo_.expected_frames) return finish();
  return std::nullopt;
}

std::optional<DemoGatherer::Outcome> DemoGatherer::poll(double wall_now) {
  if (info_pending_ && wall_now - info_wall_ > complete_timeout_) return finish();
  return std::nullopt;
}

}  // namespace ssosil_learning
