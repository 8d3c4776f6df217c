#include "ssosil_demo_bag/episode_info.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ssosil_msgs/EpisodeInfoV1.h>
#include <ssosil_msgs/EpisodeInfoV2.h>
#include <boost/make_shared.hpp>

#include "ssosil_demo_bag/bounded_message.h"
#include "ssosil_demo_bag/format.h"

namespace ssosil_demo_bag {
namespace {

// The fields every schema has, from one schema's message to another's.
template <class To, class From>
To commonFields(const From& m) {
  To f;
  f.env = m.env;
  f.task_id = m.task_id;
  f.task_name = m.task_name;
  f.seed = m.seed;
  f.success = m.success;
  f.steps = m.steps;
  f.image_width = m.image_width;
  f.image_height = m.image_height;
  f.source = m.source;
  return f;
}

// A custom connection header replaces rosbag's, so it carries the type fields too; the type
// name is the one every schema was written under.
template <class Info>
void writeAs(rosbag::Bag& bag, const ros::Time& stamp, const Info& msg) {
  auto header = boost::make_shared<ros::M_string>();
  (*header)["type"] = ros::message_traits::datatype<ssosil_msgs::EpisodeInfo>();
  (*header)["md5sum"] = ros::message_traits::md5sum<Info>();
  (*header)["message_definition"] = ros::message_traits::definition<Info>();
  (*header)["callerid"] = "/ssosil_recorder";
  (*header)["latching"] = "1";
  bag.write(EPISODE_INFO_TOPIC, stamp, msg, header);
}

}  // namespace

RecordedInfo decodeEpisodeInfo(const rosbag::MessageInstance& m) {
  RecordedInfo r;
  if (auto info = instantiateBounded<ssosil_msgs::EpisodeInfo>(m)) {
    r.info = *info;
    return r;
  }
  if (auto v2 = instantiateBounded<ssosil_msgs::EpisodeInfoV2>(m)) {
    r.info = commonFields<ssosil_msgs::EpisodeInfo>(*v2);
    r.info.max_steps = v2->max_steps;
    r.info.success_hold_steps = v2->success_hold_steps;
    r.schema = InfoSchema::BEFORE_DIGEST;
    return r;
  }
  if (auto v1 = instantiateBounded<ssosil_msgs::EpisodeInfoV1>(m)) {
    r.info = commonFields<ssosil_msgs::EpisodeInfo>(*v1);
    r.schema = InfoSchema::BEFORE_RULE;
    return r;
  }
  throw FormatError(std::string(EPISODE_INFO_TOPIC) + " is " + m.getDataType() + " (md5 " +
                    m.getMD5Sum() + "), not a ssosil_msgs/EpisodeInfo this reader knows");
}

RecordedInfo readEpisodeInfo(rosbag::Bag& bag) {
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(EPISODE_INFO_TOPIC)))
    return decodeEpisodeInfo(m);
  throw FormatError(std::string("missing topic ") + EPISODE_INFO_TOPIC);
}

void writeEpisodeInfo(rosbag::Bag& bag, const ros::Time& stamp,
                      const ssosil_msgs::EpisodeInfo& info, InfoSchema schema) {
  if (schema == InfoSchema::CURRENT) return writeAs(bag, stamp, info);
  if (schema == InfoSchema::BEFORE_RULE)
    return writeAs(bag, stamp, commonFields<ssosil_msgs::EpisodeInfoV1>(info));
  auto v2 = commonFields<ssosil_msgs::EpisodeInfoV2>(info);
  v2.max_steps = info.max_steps;
  v2.success_hold_steps = info.success_hold_steps;
  writeAs(bag, stamp, v2);
}

}  // namespace ssosil_demo_bag
