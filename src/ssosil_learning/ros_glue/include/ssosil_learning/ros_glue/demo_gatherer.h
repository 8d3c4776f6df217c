#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <ros/time.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/EpisodeInfo.h>

#include "ssosil_learning/policy/policy_runner.h"

namespace ssosil_learning {

// Assembles a demo played on topics into a RecordedDemo: frames on <prefix>/image (any
// colour encoding, converted to rgb8) or <prefix>/image/compressed, and, for a bag of our
// recorder, the latched <prefix>/episode_info after them. A demo with episode info is
// complete when steps + 1 frames are in (topics are not ordered against each other, so
// frames that arrive shortly after the info still count). A demo without it (any image
// bag: `rosbag play BAG /camera/image:=/demo/image`) is complete when its frames stop for
// `gap_seconds`, or when finish() is called. Frames whose stamp goes back (the same or
// another bag played again) or that change the image size start a new demo. The gatherer
// does not judge the demo: a frame count that does not match the info, or a single frame,
// reaches PolicyRunner::setDemo, which refuses it.
class DemoGatherer {
 public:
  struct Outcome {
    RecordedDemo demo;
    std::string error;  // non-empty: refused here (bad image encoding, size mismatch)
  };

  DemoGatherer(std::string source, double gap_seconds, double complete_timeout);

  // `wall_now`: seconds on a steady clock. Each returns a demo attempt when one finished.
  std::optional<Outcome> addImage(const sensor_msgs::Image& msg, double wall_now);
  std::optional<Outcome> addCompressedImage(const sensor_msgs::CompressedImage& msg,
                                            double wall_now);
  std::optional<Outcome> addInfo(const ssosil_msgs::EpisodeInfo& msg, double wall_now);
  // Delivers a demo whose info came but whose frames stayed short for complete_timeout, or
  // one without info whose frames stopped for gap_seconds.
  std::optional<Outcome> poll(double wall_now);
  // Delivers the frames gathered so far as a demo now (nullopt: none gathered).
  std::optional<Outcome> finish();

  std::size_t framesGathered() const { return static_cast<std::size_t>(demo_.num_frames); }
  bool waitingForFrames() const { return info_pending_; }

 private:
  void restart();
  Outcome take();
  // Adds one frame (packed rgb8 of w x h, or nullptr with `error` set) and its stamp.
  std::optional<Outcome> addFrame(const std::uint8_t* rgb, int w, int h, const ros::Time& stamp,
                                  const std::string& error, double wall_now);

  std::string source_;
  double gap_seconds_;
  double complete_timeout_;
  RecordedDemo demo_;
  std::string error_;
  ros::Time last_stamp_;
  double last_frame_wall_ = 0.0;
  bool info_pending_ = false;
  double info_wall_ = 0.0;
};

}  // namespace ssosil_learning
