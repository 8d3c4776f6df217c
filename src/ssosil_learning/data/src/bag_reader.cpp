#include "ssosil_learning/data/bag_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeInfoV1.h>
#include <ssosil_msgs/EpisodeInfoV2.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/episode_digest.h>
#include <std_msgs/Float64MultiArray.h>
#include <boost/shared_ptr.hpp>

#include "bag_records.h"
#include "bounded_message.h"
#include "ssosil_learning/data/compressed_frame.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace detail {

// A sensor_msgs/Image read without copying its pixels: `data` points into the bag's
// decompressed chunk buffer. rosbag deserializes a message straight from that buffer
// (Bag::instantiateBuffer) and keeps it until the next chunk is read, so the pointer stays
// valid until the next call on the bag; the reader copies the pixels into the dataset
// buffer at once. This saves the per-frame vector a sensor_msgs::Image would allocate and
// fill, i.e. one of the two copies of every pixel.
struct ImageView {
  ros::Time stamp;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::string encoding;
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;
  const std::uint8_t* data = nullptr;
  std::uint32_t data_size = 0;
};

}  // namespace detail
}  // namespace ssosil_learning

namespace ros {
namespace message_traits {

// Same wire type as sensor_msgs/Image, so rosbag's md5 check accepts it for that topic.
template <>
struct MD5Sum<ssosil_learning::detail::ImageView> {
  static const char* value() { return MD5Sum<sensor_msgs::Image>::value(); }
  static const char* value(const ssosil_learning::detail::ImageView&) { return value(); }
};
template <>
struct DataType<ssosil_learning::detail::ImageView> {
  static const char* value() { return DataType<sensor_msgs::Image>::value(); }
  static const char* value(const ssosil_learning::detail::ImageView&) { return value(); }
};
template <>
struct Definition<ssosil_learning::detail::ImageView> {
  static const char* value() { return Definition<sensor_msgs::Image>::value(); }
  static const char* value(const ssosil_learning::detail::ImageView&) { return value(); }
};

}  // namespace message_traits

namespace serialization {

template <>
struct Serializer<ssosil_learning::detail::ImageView> {
  // Field order of sensor_msgs/Image: header, height, width, encoding, is_bigendian, step,
  // data. IStream::advance throws StreamOverrunException on a short message.
  template <typename Stream>
  inline static void read(Stream& stream, ssosil_learning::detail::ImageView& m) {
    std::uint32_t seq = 0;
    std::uint32_t frame_id_len = 0;
    stream.next(seq);
    stream.next(m.stamp);
    stream.next(frame_id_len);
    stream.advance(frame_id_len);
    stream.next(m.height);
    stream.next(m.width);
    stream.next(m.encoding);
    stream.next(m.is_bigendian);
    stream.next(m.step);
    stream.next(m.data_size);
    m.data = stream.advance(m.data_size);
  }
};

}  // namespace serialization
}  // namespace ros

namespace ssosil_learning {
namespace detail {
namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// The current definition and EpisodeInfoV2 (before the content digest) share these fields.
template <class Info>
EpisodeInfoFields toFields(const Info& m) {
  EpisodeInfoFields f;
  f.env = m.env;
  f.task_id = m.task_id;
  f.task_name = m.task_name;
  f.seed = m.seed;
  f.success = m.success;
  f.steps = m.steps;
  f.image_width = m.image_width;
  f.image_height = m.image_height;
  f.source = m.source;
  f.max_steps = m.max_steps;
  f.success_hold_steps = m.success_hold_steps;
  return f;
}

// The episode info of a bag, of the current definition or of an earlier one (before the
// content digest, before the success rule); throws for anything else.
EpisodeInfoFields infoFields(const rosbag::MessageInstance& m) {
  if (auto info = instantiateBounded<ssosil_msgs::EpisodeInfo>(m)) {
    EpisodeInfoFields f = toFields(*info);
    f.content_digest = info->content_digest;
    return f;
  }
  if (auto v2 = instantiateBounded<ssosil_msgs::EpisodeInfoV2>(m)) return toFields(*v2);
  if (auto old = instantiateBounded<ssosil_msgs::EpisodeInfoV1>(m)) {
    EpisodeInfoFields f;
    f.env = old->env;
    f.task_id = old->task_id;
    f.task_name = old->task_name;
    f.seed = old->seed;
    f.success = old->success;
    f.steps = old->steps;
    f.image_width = old->image_width;
    f.image_height = old->image_height;
    f.source = old->source;
    // Recorded before the hold rule: pointmass episodes ran their full length and counted
    // a success when they ended on the target.
    f.success_hold_steps = f.env == "pointmass" ? EARLIER_RULE : 0;
    return f;
  }
  throw DataError(std::string(demo_bag::EPISODE_INFO_TOPIC) + " is " + m.getDataType() + " (md5 " +
                  m.getMD5Sum() + "), not a ssosil_msgs/EpisodeInfo this reader knows");
}

// Colour encodings a frame may have and the conversion of each to rgb8 (-1: none needed);
// anything else (mono, 16-bit, Bayer, YUV) is refused.
struct Encoding {
  int channels = 0;  // 0: not a colour encoding this reader takes
  int to_rgb = -1;
};

Encoding encodingOf(const std::string& name) {
  if (name == "rgb8") return {3, -1};
  if (name == "bgr8") return {3, cv::COLOR_BGR2RGB};
  if (name == "rgba8") return {4, cv::COLOR_RGBA2RGB};
  if (name == "bgra8") return {4, cv::COLOR_BGRA2RGB};
  return {};
}

// One frame as read, before it is copied: a raw image (pixels in rosbag's buffer) or a
// compressed one decoded to BGR.
struct FrameRead {
  ros::Time stamp;
  int width = 0;
  int height = 0;
  cv::Mat pixels;  // wraps the raw data or holds the decoded image
  int to_rgb = -1;
};

FrameRead readFrame(const rosbag::MessageInstance& m, bool compressed, int index) {
  auto at = [&] { return "image " + std::to_string(index); };
  FrameRead f;
  if (compressed) {
    auto img = instantiateBounded<sensor_msgs::CompressedImage>(m);
    if (!img)
      throw DataError(m.getTopic() + " is " + m.getDataType() + ", expected sensor_msgs/Image");
    f.stamp = img->header.stamp;
    try {
      f.pixels = decodeCompressedFrame(img->data.data(), img->data.size());
    } catch (const DataError& e) {
      throw DataError(at() + " (" + img->format + ") " + e.what());
    }
    f.width = f.pixels.cols;
    f.height = f.pixels.rows;
    f.to_rgb = cv::COLOR_BGR2RGB;
    return f;
  }
  auto img = m.instantiate<ImageView>();
  if (!img)
    throw DataError(m.getTopic() + " is " + m.getDataType() + ", expected sensor_msgs/Image");
  const Encoding enc = encodingOf(img->encoding);
  if (enc.channels == 0)
    throw DataError(at() + " has encoding '" + img->encoding +
                    "', expected a colour image (rgb8, bgr8, rgba8 or bgra8)");
  f.stamp = img->stamp;
  f.width = static_cast<int>(img->width);
  f.height = static_cast<int>(img->height);
  if (f.width <= 0 || f.height <= 0)
    throw DataError(at() + " is empty (" + sizeText(f.width, f.height) + ")");
  const std::size_t row = static_cast<std::size_t>(img->width) * enc.channels;
  if (img->step < row || img->data_size != static_cast<std::size_t>(img->step) * img->height)
    throw DataError(at() + " has step " + std::to_string(img->step) + " and " +
                    std::to_string(img->data_size) + " data bytes, expected " +
                    std::to_string(row) + " and " + std::to_string(row * img->height));
  // Valid until the next read from the bag (see ImageView): copied by the caller at once.
  f.pixels = cv::Mat(f.height, f.width, CV_8UC(enc.channels), const_cast<std::uint8_t*>(img->data),
                     img->step);
  f.to_rgb = enc.to_rgb;
  return f;
}

// Copies a frame to `to` (width * height * 3 bytes) as packed rgb8.
void copyRgb(const FrameRead& f, std::uint8_t* to) {
  cv::Mat out(f.height, f.width, CV_8UC3, to);
  if (f.to_rgb < 0)
    f.pixels.copyTo(out);
  else
    cv::cvtColor(f.pixels, out, f.to_rgb);
}

// One action's values, validated.
struct ActionRead {
  bool discrete = false;
  int dim = 0;
  std::vector<float> values;
};

ActionRead readAction(const ssosil_msgs::Action& act, int index) {
  auto at = [&] { return "action " + std::to_string(index); };
  ActionRead a;
  if (act.type == ssosil_msgs::Action::TYPE_CONTINUOUS) {
    a.dim = static_cast<int>(act.continuous.size());
    if (a.dim == 0) throw DataError(at() + " is continuous with no values");
    for (float v : act.continuous) {
      if (!std::isfinite(v))
        throw DataError(at() + " has a " + (std::isnan(v) ? "NaN" : "non-finite") + " value");
      a.values.push_back(v);
    }
  } else if (act.type == ssosil_msgs::Action::TYPE_DISCRETE) {
    a.discrete = true;
    a.dim = 1;
    if (act.discrete < 0 || act.discrete > 4)
      throw DataError(at() + " is discrete " + std::to_string(act.discrete) + ", expected 0..4");
    a.values.push_back(static_cast<float>(act.discrete));
  } else {
    throw DataError(at() + " has unknown type " + std::to_string(act.type));
  }
  return a;
}

// Appends one action's values; every action of an episode has the first one's type.
void appendAction(EpisodeContents& out, const ActionRead& a) {
  if (out.num_actions == 0) {
    out.discrete = a.discrete;
    out.action_dim = a.dim;
  } else if (a.discrete != out.discrete || a.dim != out.action_dim) {
    throw DataError("action " + std::to_string(out.num_actions) +
                    " changes the action type or dimension within the episode");
  }
  out.actions.insert(out.actions.end(), a.values.begin(), a.values.end());
  ++out.num_actions;
}

// What a recorded sim status says of its episode (a stand-in's or a rollout's bag).
void takeStatus(EpisodeInfoFields& info, const ssosil_msgs::EpisodeStatus& status) {
  info.env = status.env;
  info.task_id = status.task_id;
  info.task_name = status.task_name;
  info.seed = status.seed;
  info.success = status.success;
  info.max_steps = status.max_steps;
  info.success_hold_steps = static_cast<std::int32_t>(status.success_hold_steps);
}

// Size of the first frame against the dataset, or a later frame against the first.
void checkFrameSize(EpisodeContents& out, const FrameRead& f, const EpisodeExpectation& expect) {
  auto at = [&] { return "image " + std::to_string(out.num_images); };
  if (out.num_images == 0) {
    if (expect.known && (f.width != expect.width || f.height != expect.height))
      throw DatasetMismatch("image size " + sizeText(f.width, f.height) +
                            " differs from the dataset's " + sizeText(expect.width, expect.height) +
                            " (" + expect.first_file + ")");
    out.width = f.width;
    out.height = f.height;
  } else if (f.width != out.width || f.height != out.height) {
    throw DataError(at() + " is " + sizeText(f.width, f.height) + ", image 0 is " +
                    sizeText(out.width, out.height));
  }
}

// The checks every episode passes after it was read, whatever wrote the bag.
void checkEpisode(const EpisodeContents& out, const EpisodeExpectation& expect) {
  if (expect.known && !expect.env.empty() && !out.info.env.empty() && out.info.env != expect.env)
    throw DatasetMismatch("env '" + out.info.env + "' differs from the dataset's '" + expect.env +
                          "' (" + expect.first_file + ")");
  if (out.num_actions > 0 && ((out.info.env == "pointmass" && out.discrete) ||
                              (out.info.env == "pinpad" && !out.discrete)))
    throw DataError("env '" + out.info.env + "' with " +
                    (out.discrete ? "discrete" : "continuous") + " actions");
  if (expect.known && out.num_actions > 0 && expect.action_dim > 0 &&
      (out.discrete != expect.discrete || out.action_dim != expect.action_dim))
    throw DatasetMismatch(std::string("actions are ") + (out.discrete ? "discrete" : "continuous") +
                          " with " + std::to_string(out.action_dim) +
                          " value(s); the dataset's are " +
                          (expect.discrete ? "discrete" : "continuous") + " with " +
                          std::to_string(expect.action_dim) + " (" + expect.first_file + ")");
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
  checkBagRecords(path, messages);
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

namespace {

EpisodeContents readForeignEpisode(rosbag::Bag& bag, const BagTopics& topics,
                                   const EpisodeExpectation& expect, const FrameDest& dest,
                                   bool require_actions, const TopicChoice& choice);

}  // namespace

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

namespace {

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
  ssosil_msgs::EpisodeDigest digest;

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

// One episode of any other bag. Without episode info, actions are matched to frames by
// header stamp (an action's stamp is that of the observation it answers, as the sim and
// our nodes stamp them): the episode runs from the first frame an action answers to the
// frame after the last answered one. Frames before (a latched frame of an earlier state)
// and after are left out and counted; an answered frame after an unanswered one is an
// error (lost actions or a second episode). Without actions every frame is the demo's.
// The EpisodeStatus topic, where there is one, gives env, task, seed and success, and
// frames of a second episode are refused.
EpisodeContents readCommandEpisode(rosbag::Bag& bag, const BagTopics& topics,
                                   const CommandMapping& mapping, const EpisodeExpectation& expect,
                                   const FrameDest& dest);

EpisodeContents readForeignEpisode(rosbag::Bag& bag, const BagTopics& topics,
                                   const EpisodeExpectation& expect, const FrameDest& dest,
                                   bool require_actions, const TopicChoice& choice) {
  if (topics.command) return readCommandEpisode(bag, topics, *choice.command, expect, dest);
  if (topics.action.empty() && require_actions)
    throw DataError("no ssosil_msgs/Action topic (topics read: " + topics.text() +
                    "): a bag without actions can condition a policy but is no training demo");
  EpisodeContents out;
  out.info.source = FOREIGN_SOURCE;
  out.info.topics = topics.text();

  std::map<std::uint64_t, ActionRead> answers;  // by the stamp of the frame answered
  if (!topics.action.empty()) {
    int index = 0;
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.action))) {
      auto act = instantiateBounded<ssosil_msgs::Action>(m);
      if (!act) throw DataError(topics.action + " is " + m.getDataType());
      ActionRead a = readAction(*act, index++);
      // The first answer counts: a repeated one (an action sent again) was not applied.
      answers.emplace(act->header.stamp.toNSec(), std::move(a));
    }
  }
  std::map<std::uint64_t, ssosil_msgs::EpisodeStatus::ConstPtr> statuses;
  if (!topics.status.empty())
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.status)))
      if (auto st = instantiateBounded<ssosil_msgs::EpisodeStatus>(m))
        statuses[st->header.stamp.toNSec()] = st;  // the latest status of an observation
  auto statusOf = [&](const ros::Time& stamp) -> ssosil_msgs::EpisodeStatus::ConstPtr {
    const auto it = statuses.find(stamp.toNSec());
    return it == statuses.end() ? nullptr : it->second;
  };
  // Without actions, the demo is the bag's last episode (by status).
  const bool by_answers = !answers.empty();
  const std::uint64_t last_episode = statuses.empty() ? 0 : statuses.rbegin()->second->episode;

  enum class Phase { Before, In, After } phase = by_answers ? Phase::Before : Phase::In;
  ssosil_msgs::EpisodeStatus::ConstPtr status;  // of the last frame kept that has one
  bool last_answered = false;
  int index = -1;
  int last_kept = -1;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.image))) {
    ++index;
    const FrameRead f = readFrame(m, topics.compressed, index);
    const auto answer = answers.find(f.stamp.toNSec());
    const bool answered = answer != answers.end();
    const auto st = statusOf(f.stamp);
    // Left out: frames of an earlier episode, and frames before the first answered one
    // (e.g. a latched frame of an earlier state).
    if (!by_answers && st && st->episode != last_episode) continue;
    if (phase == Phase::Before && !answered) continue;
    if (phase == Phase::After) {
      if (answered)
        throw DataError("image " + std::to_string(index) + " is answered by an action, image " +
                        std::to_string(last_kept) +
                        " before it was not (lost actions, or more than one episode: record "
                        "one episode per bag)");
      continue;
    }
    phase = Phase::In;
    if (st && status && st->episode != status->episode)
      throw DataError("frames of episodes " + std::to_string(status->episode) + " and " +
                      std::to_string(st->episode) + " (by " + topics.status +
                      "): record one episode per bag");
    if (st) status = st;
    checkFrameSize(out, f, expect);
    const std::size_t frame_bytes = static_cast<std::size_t>(f.width) * f.height * 3;
    if (std::uint8_t* to = dest(static_cast<std::size_t>(out.num_images), frame_bytes))
      copyRgb(f, to);
    ++out.num_images;
    last_answered = answered;
    last_kept = index;
    if (by_answers && !answered) {
      phase = Phase::After;  // the episode's last observation
      continue;
    }
    if (by_answers) appendAction(out, answer->second);
  }
  if (last_answered && out.num_actions > 0) {
    // The bag ends before the observation the last action led to: that action is no step.
    --out.num_actions;
    out.actions.resize(out.actions.size() - static_cast<std::size_t>(out.action_dim));
  }
  if (out.num_images == 0)
    throw DataError(index < 0 ? "no frames on " + topics.image
                              : "no frame on " + topics.image + " is answered by an action on " +
                                    topics.action + " (matched by header stamp)");
  if (require_actions && out.num_actions == 0)
    throw DataError("empty episode (" + std::to_string(out.num_images) +
                    " frame(s), no action answering one)");

  EpisodeInfoFields& info = out.info;
  info.steps = static_cast<std::uint32_t>(by_answers ? out.num_actions : out.num_images - 1);
  info.image_width = static_cast<std::uint32_t>(out.width);
  info.image_height = static_cast<std::uint32_t>(out.height);
  if (status) {
    takeStatus(info, *status);
  } else if (out.num_actions > 0) {
    // Only the benchmark envs are known, one by each action type.
    info.env = out.discrete ? "pinpad" : "pointmass";
  }
  checkEpisode(out, expect);
  return out;
}

// The slot values of one recorded command of the robot file's type.
std::vector<double> commandSlots(const rosbag::MessageInstance& m, const CommandMapping& c,
                                 int index) {
  auto twist = [](const geometry_msgs::Twist& t) {
    return std::vector<double>{t.linear.x,  t.linear.y,  t.linear.z,
                               t.angular.x, t.angular.y, t.angular.z};
  };
  auto refuse = [&] { return DataError(m.getTopic() + " is " + m.getDataType()); };
  if (c.type == CommandType::Twist) {
    auto t = instantiateBounded<geometry_msgs::Twist>(m);
    if (!t) throw refuse();
    return twist(*t);
  }
  if (c.type == CommandType::TwistStamped) {
    auto t = instantiateBounded<geometry_msgs::TwistStamped>(m);
    if (!t) throw refuse();
    return twist(t->twist);
  }
  auto a = instantiateBounded<std_msgs::Float64MultiArray>(m);
  if (!a) throw refuse();
  if (static_cast<int>(a->data.size()) != c.slots)
    throw DataError(m.getTopic() + " command " + std::to_string(index) + " has " +
                    std::to_string(a->data.size()) + " values, the robot file says size " +
                    std::to_string(c.slots));
  return a->data;
}

// The times commands are paired by, one per frame: when it was taken (its header stamp),
// so that a command the bag received before the frame it answers (two connections to the
// recorder, no order between them) still pairs with that frame. Stamps count only where
// they agree with the bag's clock: set, in order, none after its frame's receipt, and the
// median frame received within 0.5 s of its stamp (a latched frame may be older);
// otherwise (unset stamps, another host's clock) the bag's receive times.
std::vector<ros::Time> framePairingTimes(rosbag::Bag& bag, const BagTopics& topics) {
  std::vector<ros::Time> received, stamps;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.image))) {
    received.push_back(m.getTime());
    if (topics.compressed) {
      if (auto img = instantiateBounded<sensor_msgs::CompressedImage>(m))
        stamps.push_back(img->header.stamp);
    } else if (auto img = m.instantiate<ImageView>()) {
      stamps.push_back(img->stamp);
    }
  }
  if (received.empty()) throw DataError("no frames on " + topics.image);
  if (stamps.size() != received.size()) return received;  // unreadable: readFrame says why
  std::vector<double> lags;
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    lags.push_back((received[i] - stamps[i]).toSec());
    if (stamps[i].isZero() || lags.back() < -0.01 || (i > 0 && stamps[i] < stamps[i - 1]))
      return received;
  }
  std::nth_element(lags.begin(), lags.begin() + lags.size() / 2, lags.end());
  return lags[lags.size() / 2] <= 0.5 ? stamps : received;
}

// One episode whose actions are a robot's commands (see TopicChoice::command). Commands
// carry no observation stamp, so they are paired by time: each command with the latest
// frame taken before the bag received it (framePairingTimes); of several, the last counts
// (what the robot executed when the next frame came); a frame with none keeps the one before
// (a robot executes its last command until told otherwise). The episode runs from the first frame
// with a command to the frame after the last one; frames before and after are left out.
EpisodeContents readCommandEpisode(rosbag::Bag& bag, const BagTopics& topics,
                                   const CommandMapping& mapping, const EpisodeExpectation& expect,
                                   const FrameDest& dest) {
  EpisodeContents out;
  out.info.source = FOREIGN_SOURCE;
  out.info.topics = topics.text();
  const std::vector<ros::Time> frame_times = framePairingTimes(bag, topics);
  std::vector<std::optional<std::vector<float>>> command_of(frame_times.size());
  int index = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.action))) {
    std::string error;
    const auto action = mapping.toAction(commandSlots(m, mapping, index), &error);
    if (!action)
      throw DataError(topics.action + " command " + std::to_string(index) + ": " + error);
    ++index;
    const auto after = std::upper_bound(frame_times.begin(), frame_times.end(), m.getTime());
    if (after != frame_times.begin()) command_of[after - frame_times.begin() - 1] = *action;
  }
  std::size_t first = 0;
  while (first < command_of.size() && !command_of[first]) ++first;
  if (first == command_of.size())
    throw DataError(index == 0
                        ? "no commands on " + topics.action
                        : "no command on " + topics.action + " after a frame on " + topics.image +
                              " (paired by the frames' stamps or the time "
                              "the bag received them)");
  std::size_t last = command_of.size() - 1;
  while (!command_of[last]) --last;
  // The frame the last command led to; a bag that ends first loses that command.
  const std::size_t end = std::min(last + 1, frame_times.size() - 1);

  std::map<std::uint64_t, ssosil_msgs::EpisodeStatus::ConstPtr> statuses;
  if (!topics.status.empty())
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.status)))
      if (auto st = instantiateBounded<ssosil_msgs::EpisodeStatus>(m))
        statuses[st->header.stamp.toNSec()] = st;
  ssosil_msgs::EpisodeStatus::ConstPtr status;
  const std::vector<float>* held = nullptr;
  std::size_t i = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(topics.image))) {
    if (i < first || i > end) {
      ++i;
      continue;
    }
    const FrameRead f = readFrame(m, topics.compressed, static_cast<int>(i));
    const auto st = statuses.find(f.stamp.toNSec());
    if (st != statuses.end()) {
      if (status && st->second->episode != status->episode)
        throw DataError("frames of episodes " + std::to_string(status->episode) + " and " +
                        std::to_string(st->second->episode) + " (by " + topics.status +
                        "): record one episode per bag");
      status = st->second;
    }
    checkFrameSize(out, f, expect);
    const std::size_t frame_bytes = static_cast<std::size_t>(f.width) * f.height * 3;
    if (std::uint8_t* to = dest(static_cast<std::size_t>(out.num_images), frame_bytes))
      copyRgb(f, to);
    ++out.num_images;
    if (i < end) {
      if (command_of[i]) held = &*command_of[i];
      ActionRead a;
      a.discrete = mapping.discrete();
      a.dim = mapping.actionDim();
      a.values = *held;
      appendAction(out, a);
    }
    ++i;
  }
  if (out.num_actions == 0)
    throw DataError("empty episode (" + std::to_string(out.num_images) +
                    " frame(s): the only command came after the last frame)");
  EpisodeInfoFields& info = out.info;
  info.steps = static_cast<std::uint32_t>(out.num_actions);
  info.image_width = static_cast<std::uint32_t>(out.width);
  info.image_height = static_cast<std::uint32_t>(out.height);
  if (status) {
    takeStatus(info, *status);
  } else {
    info.env = out.discrete ? "pinpad" : "pointmass";
  }
  checkEpisode(out, expect);
  return out;
}

}  // namespace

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
