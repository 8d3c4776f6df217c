#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <ros/time.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/EpisodeInfo.h>

#include "ssosil_learning/policy_runner.h"

namespace ssosil_learning {

// Assembles a demo played on topics (`rosbag play --prefix /demo bag`: <prefix>/image frames,
// then the latched <prefix>/episode_info) into a RecordedDemo. A demo is complete when its
// episode info has arrived and steps + 1 frames are in; topics are not ordered against each
// other, so frames that arrive shortly after the info still count. Frames whose stamp goes
// back (the same or another bag played again), that come after a pause longer than
// `gap_seconds` or that change the image size start a new demo. The gatherer does not judge
// the demo: a frame count that does not match the info reaches PolicyRunner::setDemo, which
// refuses it as truncated.
class DemoGatherer {
 public:
  struct Outcome {
    RecordedDemo demo;
    std::string error;  // non-empty: refused here (bad image encoding, size mismatch)
  };

  DemoGatherer(std::string source, double gap_seconds, double complete_timeout);

  // `wall_now`: seconds on a steady clock. Each returns a demo attempt when one finished.
  std::optional<Outcome> addImage(const sensor_msgs::Image& msg, double wall_now);
  std::optional<Outcome> addInfo(const ssosil_msgs::EpisodeInfo& msg, double wall_now);
  // Delivers a demo whose info came but whose frames stayed short for complete_timeout.
  std::optional<Outcome> poll(double wall_now);

  std::size_t framesGathered() const { return static_cast<std::size_t>(demo_.num_frames); }
  bool waitingForFrames() const { return info_pending_; }

 private:
  void restart();
  Outcome finish();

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
