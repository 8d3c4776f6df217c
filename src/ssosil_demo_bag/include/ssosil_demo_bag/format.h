#pragma once
// The demo-bag format: one bag per episode, as the recorder writes it and every reader
// expects it, whatever namespace the nodes ran in.
//
//   /status        ssosil_msgs/EpisodeStatus   the sim's status of each observation
//   /image         sensor_msgs/Image, rgb8     the observation's frame (steps + 1 of them)
//   /action        ssosil_msgs/Action          the action applied to it (steps of them)
//   /episode_info  ssosil_msgs/EpisodeInfo     last, latched: the episode's summary and the
//                                              content digest of its images and actions
//
// Messages of one observation share its stamp and are written status, image, action; the
// bag's clock starts at EPISODE_START. The episode info's schema has changed twice; readers
// take every version (episode_info.h).

#include <stdexcept>

#include <ros/time.h>

namespace ssosil_demo_bag {

constexpr const char* IMAGE_TOPIC = "/image";
constexpr const char* ACTION_TOPIC = "/action";
constexpr const char* STATUS_TOPIC = "/status";
constexpr const char* EPISODE_INFO_TOPIC = "/episode_info";

// Bag time of an episode's first observation; rosbag refuses stamps below ros::TIME_MIN.
inline const ros::Time EPISODE_START(1.0);

// A bag that does not hold what the format says (an unknown episode info, none at all).
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ssosil_demo_bag
