#pragma once
// The episode info of a demo bag in each schema it was ever recorded in. The type name in
// the bag is always ssosil_msgs/EpisodeInfo; its md5 tells the schema apart:
//   BEFORE_RULE    env .. source (ssosil_msgs/EpisodeInfoV1)
//   BEFORE_DIGEST  + max_steps, success_hold_steps (ssosil_msgs/EpisodeInfoV2)
//   CURRENT        + content_digest (ssosil_msgs/EpisodeInfo)

#include <string>

#include <ssosil_msgs/EpisodeInfo.h>

#include <ros/time.h>

namespace rosbag {
class Bag;
class MessageInstance;
}  // namespace rosbag

namespace ssosil_demo_bag {

enum class InfoSchema { BEFORE_RULE = 1, BEFORE_DIGEST = 2, CURRENT = 3 };

struct RecordedInfo {
  // The fields the schema has; the others keep their defaults (0, "").
  ssosil_msgs::EpisodeInfo info;
  InfoSchema schema = InfoSchema::CURRENT;
};

// The episode info in `m`, of any schema. Throws FormatError for another type and
// ros::serialization::StreamOverrunException for a message its bytes cannot hold.
RecordedInfo decodeEpisodeInfo(const rosbag::MessageInstance& m);

// The episode info of an open bag (its EPISODE_INFO_TOPIC); throws FormatError without one.
RecordedInfo readEpisodeInfo(rosbag::Bag& bag);

// Writes `info` to the bag's EPISODE_INFO_TOPIC as `schema` holds it (an earlier schema: as a
// recorder of its time did, for readers' tests), latched so `rosbag play` latches it.
void writeEpisodeInfo(rosbag::Bag& bag, const ros::Time& stamp,
                      const ssosil_msgs::EpisodeInfo& info,
                      InfoSchema schema = InfoSchema::CURRENT);

}  // namespace ssosil_demo_bag
