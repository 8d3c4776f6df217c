#include "ssosil_learning/data/bag_reader.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ssosil_demo_bag/bag_records.h>
#include <ssosil_demo_bag/bounded_message.h>
#include <ssosil_demo_bag/episode_digest.h>
#include <ssosil_demo_bag/episode_info.h>
#include <ssosil_demo_bag/format.h>
#include <ssosil_msgs/Action.h>

#include "bag_messages.h"
#include "foreign_episode.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace detail {
namespace {

namespace demo_bag = ssosil_demo_bag;
using ssosil_demo_bag::instantiateBounded;

// A recorded episode info as the reader's fields. Recorded before the hold rule (the first
// schema): pointmass episodes ran their full length and counted a success when they ended on
// the target.
EpisodeInfoFields infoFields(const rosbag::MessageInstance& m) {
  demo_bag::RecordedInfo r;
  try {
    r = demo_bag::decodeEpisodeInfo(m);
  } catch (const demo_bag::FormatError& e) {
    throw DataError(e.what());
  }
  EpisodeInfoFields f;
  f.env = r.info.env;
  f.task_id = r.info.task_id;
  f.task_name = r.info.task_name;
  f.seed = r.info.seed;
  f.success = r.info.success;
  f.steps = r.info.steps;
  f.image_width = r.info.image_width;
  f.image_height = r.info.image_height;
  f.source = r.info.source;
  f.max_steps = r.info.max_steps;
  f.success_hold_steps = static_cast<std::int32_t>(r.info.success_hold_steps);
  if (r.schema == demo_bag::InfoSchema::BEFORE_RULE)
    f.success_hold_steps = f.env == "pointmass" ? EARLIER_RULE : 0;
  f.content_digest = r.info.content_digest;
  return f;
}

bool isImageType(const std::string& type) {
  return type == "sensor_msgs/Image" || type == "sensor_msgs/CompressedImage";
}

std::string joinTopics(const std::vector<std::string>& topics) {
  std::string out;
  for (const std::string& t : topics) out += (out.empty() ? "" : ", ") + t;
  return out;
}

// The topics of `bag` (see BagTopics).
BagTopics findTopics(rosbag::Bag& bag, const TopicChoice& choice) {
  std::map<std::string, std::string> types;  // topic -> type
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) types[c->topic] = c->datatype;
  BagTopics t;
  if (types.count(demo_bag::EPISODE_INFO_TOPIC)) {
    t.recorder = true;
    t.image = demo_bag::IMAGE_TOPIC;
    t.action = demo_bag::ACTION_TOPIC;
    return t;
  }
  auto ofType = [&](const std::function<bool(const std::string&)>& pred) {
    std::vector<std::string> out;
    for (const auto& [topic, type] : types)
      if (pred(type)) out.push_back(topic);
    return out;
  };
  std::vector<std::string> all_topics;
  for (const auto& kv : types) all_topics.push_back(kv.first);
  const std::vector<std::string> images = ofType(isImageType);
  if (!choice.image.empty()) {
    const auto it = types.find(choice.image);
    if (it == types.end())
      throw DataError("no topic " + choice.image + " (image topics: " +
                      (images.empty() ? std::string("none") : joinTopics(images)) + ")");
    if (!isImageType(it->second))
      throw DataError(choice.image + " is " + it->second +
                      ", not sensor_msgs/Image or sensor_msgs/CompressedImage");
    t.image = choice.image;
  } else if (images.size() == 1) {
    t.image = images[0];
  } else if (images.empty()) {
    throw DataError("no image topic (sensor_msgs/Image or sensor_msgs/CompressedImage); topics: " +
                    (all_topics.empty() ? std::string("none") : joinTopics(all_topics)));
  } else {
    throw DataError(std::to_string(images.size()) + " image topics (" + joinTopics(images) +
                    "): choose one (image_topic)");
  }
  t.compressed = types[t.image] == "sensor_msgs/CompressedImage";

  const std::vector<std::string> actions =
      ofType([](const std::string& type) { return type == "ssosil_msgs/Action"; });
  if (choice.command) {
    const CommandMapping& c = *choice.command;
    const auto it = types.find(c.topic);
    if (it == types.end())
      throw DataError("no command topic " + c.topic + " (the robot file's; topics: " +
                      (all_topics.empty() ? std::string("none") : joinTopics(all_topics)) + ")");
    if (it->second != c.type_name)
      throw DataError(c.topic + " is " + it->second + ", the robot file says " + c.type_name);
    t.action = c.topic;
    t.command = true;
  } else if (!choice.action.empty()) {
    const auto it = types.find(choice.action);
    if (it == types.end() || it->second != "ssosil_msgs/Action")
      throw DataError("no ssosil_msgs/Action topic " + choice.action + " (action topics: " +
                      (actions.empty() ? std::string("none") : joinTopics(actions)) + ")");
    t.action = choice.action;
  } else if (actions.size() == 1) {
    t.action = actions[0];
  } else if (actions.size() > 1) {
    std::vector<std::string> applied;
    for (const std::string& a : actions)
      if (a.size() >= 15 && a.compare(a.size() - 15, 15, "/action_applied") == 0)
        applied.push_back(a);
    if (applied.size() != 1)
      throw DataError(std::to_string(actions.size()) + " action topics (" + joinTopics(actions) +
                      "): choose one (action_topic)");
    t.action = applied[0];
  }
  const std::vector<std::string> statuses =
      ofType([](const std::string& type) { return type == "ssosil_msgs/EpisodeStatus"; });
  if (statuses.size() == 1) t.status = statuses[0];
  return t;
}

// One episode of a bag our recorder wrote (see BagReader::readEpisode).
EpisodeContents readRecorderEpisode(rosbag::Bag& bag, const EpisodeExpectation& expect,
                                    const FrameDest& dest) {
  // One view over the three topics, in bag order: the recorder writes the episode info last
  // and a bag's chunks are then decompressed once each, in file order.
  rosbag::View view(
      bag, rosbag::TopicQuery(std::vector<std::string>{
               demo_bag::IMAGE_TOPIC, demo_bag::ACTION_TOPIC, demo_bag::EPISODE_INFO_TOPIC}));
  EpisodeContents out;
  bool have_info = false;
  demo_bag::EpisodeDigest digest;

  for (const rosbag::MessageInstance& m : view) {
    const std::string& topic = m.getTopic();
    if (topic == demo_bag::IMAGE_TOPIC) {
      const FrameRead f = readFrame(m, false, out.num_images);
      checkFrameSize(out, f, expect);
      const std::size_t frame_bytes = static_cast<std::size_t>(f.width) * f.height * 3;
      if (std::uint8_t* to = dest(static_cast<std::size_t>(out.num_images), frame_bytes))
        copyRgb(f, to);
      // f.pixels wraps the message's own bytes (step * height of them, as readFrame checked).
      digest.addImage(m.getTime().toNSec(), f.width, f.height, f.pixels.data,
                      f.pixels.step[0] * static_cast<std::size_t>(f.height));
      ++out.num_images;
    } else if (topic == demo_bag::ACTION_TOPIC) {
      auto act = instantiateBounded<ssosil_msgs::Action>(m);
      if (!act) throw DataError("/action is " + m.getDataType() + ", expected ssosil_msgs/Action");
      // The type is compared with the dataset's after the loop, once env mismatches (the
      // likelier cause) can be named first.
      appendAction(out, readAction(*act, out.num_actions));
      digest.addAction(m.getTime().toNSec(), *act);
    } else if (topic == demo_bag::EPISODE_INFO_TOPIC && !have_info) {
      out.info = infoFields(m);
      have_info = true;
    }
  }

  if (out.num_images == 0) throw DataError(std::string("missing topic ") + demo_bag::IMAGE_TOPIC);
  if (!have_info) throw DataError(std::string("missing topic ") + demo_bag::EPISODE_INFO_TOPIC);
  if (out.num_actions == 0) {
    if (out.num_images > 1) throw DataError(std::string("missing topic ") + demo_bag::ACTION_TOPIC);
    throw DataError("empty episode (0 actions)");
  }
  if (out.num_images != out.num_actions + 1)
    throw DataError(std::to_string(out.num_images) + " images for " +
                    std::to_string(out.num_actions) + " actions (expected actions + 1)");
  if (out.info.steps != static_cast<std::uint32_t>(out.num_actions))
    throw DataError("episode_info says " + std::to_string(out.info.steps) +
                    " steps but the bag holds " + std::to_string(out.num_actions) + " actions");
  if (out.info.env.empty()) throw DataError("episode_info has an empty env");
  if (out.info.image_width != static_cast<std::uint32_t>(out.width) ||
      out.info.image_height != static_cast<std::uint32_t>(out.height))
    throw DataError("episode_info says images are " +
                    sizeText(out.info.image_width, out.info.image_height) + ", they are " +
                    sizeText(out.width, out.height));
  if (!out.info.content_digest.empty()) {
    const std::string read = digest.text();
    if (read != out.info.content_digest)
      throw DataError(
          "content digest mismatch: the frames or actions are not the ones recorded "
          "(recorded " +
          out.info.content_digest + ", read " + read + ")");
  }
  checkEpisode(out, expect);
  out.verified = !out.info.content_digest.empty();
  return out;
}

}  // namespace

std::string BagTopics::text() const {
  std::string out = image;
  if (!action.empty()) out += ", " + action;
  if (!status.empty()) out += ", " + status;
  return out;
}

BagReader::BagReader() : bag_(std::make_unique<rosbag::Bag>()) {}

BagReader::~BagReader() = default;

template <typename F>
auto BagReader::withBag(const std::string& path, bool messages, F&& body) -> decltype(body()) {
  demo_bag::checkBagRecords(path, messages);
  try {
    bag_->open(path, rosbag::bagmode::Read);
    auto result = body();
    bag_->close();  // also resets rosbag's decompressed-chunk cache for the next file
    return result;
  } catch (const DataError&) {
    bag_->close();  // the bag was read fine; its contents were refused
    throw;
  } catch (...) {
    bag_ = std::make_unique<rosbag::Bag>();
    throw;
  }
}

BagCounts BagReader::countMessages(const std::string& path, const TopicChoice& choice) {
  return withBag(path, false, [&] {
    BagCounts c;
    c.topics = findTopics(*bag_, choice);
    // View::size() sums the index entries of the matching connections: no chunk is read.
    c.images = rosbag::View(*bag_, rosbag::TopicQuery(c.topics.image)).size();
    if (!c.topics.action.empty())
      c.actions = rosbag::View(*bag_, rosbag::TopicQuery(c.topics.action)).size();
    if (c.topics.recorder)
      c.infos = rosbag::View(*bag_, rosbag::TopicQuery(demo_bag::EPISODE_INFO_TOPIC)).size();
    return c;
  });
}

EpisodeInfoFields BagReader::readEpisodeInfo(const std::string& path, const TopicChoice& choice) {
  return withBag(path, true, [&] {
    const BagTopics topics = findTopics(*bag_, choice);
    if (!topics.recorder) {
      const FrameDest none = [](std::size_t, std::size_t) -> std::uint8_t* { return nullptr; };
      return readForeignEpisode(*bag_, topics, {}, none, false, choice).info;
    }
    rosbag::View view(*bag_, rosbag::TopicQuery(demo_bag::EPISODE_INFO_TOPIC));
    for (const rosbag::MessageInstance& m : view) return infoFields(m);
    throw DataError(std::string("missing topic ") + demo_bag::EPISODE_INFO_TOPIC);
  });
}

EpisodeContents BagReader::readEpisode(const std::string& path, const EpisodeExpectation& expect,
                                       const FrameDest& dest, const TopicChoice& choice,
                                       bool require_actions) {
  return withBag(path, true, [&] {
    const BagTopics topics = findTopics(*bag_, choice);
    if (topics.recorder) return readRecorderEpisode(*bag_, expect, dest);
    return readForeignEpisode(*bag_, topics, expect, dest, require_actions, choice);
  });
}

}  // namespace detail
}  // namespace ssosil_learning
