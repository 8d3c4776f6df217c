#include "data/bag_reader.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeInfoV1.h>
#include <ssosil_msgs/EpisodeInfoV2.h>
#include <ssosil_msgs/episode_digest.h>
#include <boost/shared_ptr.hpp>

#include "ssosil_learning/errors.h"

namespace ssosil_learning {
namespace detail {

// A sensor_msgs/Image read without copying its pixels: `data` points into the bag's
// decompressed chunk buffer. rosbag deserializes a message straight from that buffer
// (Bag::instantiateBuffer) and keeps it until the next chunk is read, so the pointer stays
// valid until the next call on the bag; the reader copies the pixels into the dataset
// buffer at once. This saves the per-frame vector a sensor_msgs::Image would allocate and
// fill, i.e. one of the two copies of every pixel.
struct ImageView {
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
    ros::Time stamp;
    std::uint32_t frame_id_len = 0;
    stream.next(seq);
    stream.next(stamp);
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
  if (auto info = m.instantiate<ssosil_msgs::EpisodeInfo>()) {
    EpisodeInfoFields f = toFields(*info);
    f.content_digest = info->content_digest;
    return f;
  }
  if (auto v2 = m.instantiate<ssosil_msgs::EpisodeInfoV2>()) return toFields(*v2);
  if (auto old = m.instantiate<ssosil_msgs::EpisodeInfoV1>()) {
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
  throw DataError(std::string(EPISODE_INFO_TOPIC) + " is " + m.getDataType() + " (md5 " +
                  m.getMD5Sum() + "), not a ssosil_msgs/EpisodeInfo this reader knows");
}

}  // namespace

BagReader::BagReader() : bag_(std::make_unique<rosbag::Bag>()) {}

BagReader::~BagReader() = default;

template <typename F>
auto BagReader::withBag(const std::string& path, F&& body) -> decltype(body()) {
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

BagCounts BagReader::countMessages(const std::string& path) {
  return withBag(path, [&] {
    BagCounts c;
    // View::size() sums the index entries of the matching connections: no chunk is read.
    c.images = rosbag::View(*bag_, rosbag::TopicQuery(IMAGE_TOPIC)).size();
    c.actions = rosbag::View(*bag_, rosbag::TopicQuery(ACTION_TOPIC)).size();
    c.infos = rosbag::View(*bag_, rosbag::TopicQuery(EPISODE_INFO_TOPIC)).size();
    return c;
  });
}

EpisodeInfoFields BagReader::readEpisodeInfo(const std::string& path) {
  return withBag(path, [&] {
    rosbag::View view(*bag_, rosbag::TopicQuery(EPISODE_INFO_TOPIC));
    for (const rosbag::MessageInstance& m : view) return infoFields(m);
    throw DataError(std::string("missing topic ") + EPISODE_INFO_TOPIC);
  });
}

namespace {

// One episode from an open bag (see BagReader::readEpisode).
EpisodeContents readOpenEpisode(rosbag::Bag& bag, const EpisodeExpectation& expect,
                                const FrameDest& dest) {
  // One view over the three topics, in bag order: the recorder writes the episode info last
  // and a bag's chunks are then decompressed once each, in file order.
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{IMAGE_TOPIC, ACTION_TOPIC,
                                                                     EPISODE_INFO_TOPIC}));
  EpisodeContents out;
  bool have_info = false;
  bool have_action_type = false;
  std::size_t frame_bytes = 0;
  ssosil_msgs::EpisodeDigest digest;

  for (const rosbag::MessageInstance& m : view) {
    const std::string& topic = m.getTopic();
    if (topic == IMAGE_TOPIC) {
      auto img = m.instantiate<ImageView>();
      if (!img) throw DataError("/image is " + m.getDataType() + ", expected sensor_msgs/Image");
      // Message text built only on failure.
      auto at = [&] { return "image " + std::to_string(out.num_images); };
      if (img->encoding != "rgb8")
        throw DataError(at() + " has encoding '" + img->encoding + "', expected rgb8");
      const int w = static_cast<int>(img->width);
      const int h = static_cast<int>(img->height);
      if (out.num_images == 0) {
        if (w <= 0 || h <= 0) throw DataError(at() + " is empty (" + sizeText(w, h) + ")");
        if (expect.known && (w != expect.width || h != expect.height))
          throw DatasetMismatch("image size " + sizeText(w, h) + " differs from the dataset's " +
                                sizeText(expect.width, expect.height) + " (" + expect.first_file +
                                ")");
        out.width = w;
        out.height = h;
        frame_bytes = static_cast<std::size_t>(w) * h * 3;
      } else if (w != out.width || h != out.height) {
        throw DataError(at() + " is " + sizeText(w, h) + ", image 0 is " +
                        sizeText(out.width, out.height));
      }
      if (img->step != img->width * 3 || img->data_size != frame_bytes)
        throw DataError(at() + " has step " + std::to_string(img->step) + " and " +
                        std::to_string(img->data_size) + " data bytes, expected " +
                        std::to_string(img->width * 3) + " and " + std::to_string(frame_bytes));
      // Copied at once: img->data is only valid until the next read from the bag.
      if (std::uint8_t* to = dest(static_cast<std::size_t>(out.num_images), frame_bytes))
        std::memcpy(to, img->data, frame_bytes);
      digest.addImage(m.getTime().toNSec(), img->width, img->height, img->data, frame_bytes);
      ++out.num_images;
    } else if (topic == ACTION_TOPIC) {
      auto act = m.instantiate<ssosil_msgs::Action>();
      if (!act) throw DataError("/action is " + m.getDataType() + ", expected ssosil_msgs/Action");
      auto at = [&] { return "action " + std::to_string(out.num_actions); };
      bool discrete = false;
      int dim = 0;
      if (act->type == ssosil_msgs::Action::TYPE_CONTINUOUS) {
        dim = static_cast<int>(act->continuous.size());
        if (dim == 0) throw DataError(at() + " is continuous with no values");
      } else if (act->type == ssosil_msgs::Action::TYPE_DISCRETE) {
        discrete = true;
        dim = 1;
        if (act->discrete < 0 || act->discrete > 4)
          throw DataError(at() + " is discrete " + std::to_string(act->discrete) +
                          ", expected 0..4");
      } else {
        throw DataError(at() + " has unknown type " + std::to_string(act->type));
      }
      if (!have_action_type) {
        // Compared with the dataset after the loop, once env mismatches (the likelier
        // cause) can be named first.
        have_action_type = true;
        out.discrete = discrete;
        out.action_dim = dim;
      } else if (discrete != out.discrete || dim != out.action_dim) {
        throw DataError(at() + " changes the action type or dimension within the episode");
      }
      if (discrete) {
        out.actions.push_back(static_cast<float>(act->discrete));
      } else {
        for (int k = 0; k < dim; ++k) {
          const float v = act->continuous[k];
          if (!std::isfinite(v))
            throw DataError(at() + " has a " + (std::isnan(v) ? "NaN" : "non-finite") + " value");
          out.actions.push_back(v);
        }
      }
      digest.addAction(m.getTime().toNSec(), *act);
      ++out.num_actions;
    } else if (topic == EPISODE_INFO_TOPIC && !have_info) {
      out.info = infoFields(m);
      have_info = true;
    }
  }

  if (out.num_images == 0) throw DataError(std::string("missing topic ") + IMAGE_TOPIC);
  if (!have_info) throw DataError(std::string("missing topic ") + EPISODE_INFO_TOPIC);
  if (out.num_actions == 0) {
    if (out.num_images > 1) throw DataError(std::string("missing topic ") + ACTION_TOPIC);
    throw DataError("empty episode (0 actions)");
  }
  if (out.num_images != out.num_actions + 1)
    throw DataError(std::to_string(out.num_images) + " images for " +
                    std::to_string(out.num_actions) + " actions (expected actions + 1)");
  if (out.info.steps != static_cast<std::uint32_t>(out.num_actions))
    throw DataError("episode_info says " + std::to_string(out.info.steps) +
                    " steps but the bag holds " + std::to_string(out.num_actions) + " actions");
  if (out.info.env.empty()) throw DataError("episode_info has an empty env");
  if (expect.known && out.info.env != expect.env)
    throw DatasetMismatch("env '" + out.info.env + "' differs from the dataset's '" + expect.env +
                          "' (" + expect.first_file + ")");
  if (out.info.image_width != static_cast<std::uint32_t>(out.width) ||
      out.info.image_height != static_cast<std::uint32_t>(out.height))
    throw DataError("episode_info says images are " +
                    sizeText(out.info.image_width, out.info.image_height) + ", they are " +
                    sizeText(out.width, out.height));
  if ((out.info.env == "pointmass" && out.discrete) || (out.info.env == "pinpad" && !out.discrete))
    throw DataError("env '" + out.info.env + "' with " +
                    (out.discrete ? "discrete" : "continuous") + " actions");
  if (!out.info.content_digest.empty()) {
    const std::string read = digest.text();
    if (read != out.info.content_digest)
      throw DataError(
          "content digest mismatch: the frames or actions are not the ones recorded "
          "(recorded " +
          out.info.content_digest + ", read " + read + ")");
    out.verified = true;
  }
  if (expect.known && (out.discrete != expect.discrete || out.action_dim != expect.action_dim))
    throw DatasetMismatch(std::string("actions are ") + (out.discrete ? "discrete" : "continuous") +
                          " with " + std::to_string(out.action_dim) +
                          " value(s); the dataset's are " +
                          (expect.discrete ? "discrete" : "continuous") + " with " +
                          std::to_string(expect.action_dim) + " (" + expect.first_file + ")");
  return out;
}

}  // namespace

EpisodeContents BagReader::readEpisode(const std::string& path, const EpisodeExpectation& expect,
                                       const FrameDest& dest) {
  return withBag(path, [&] { return readOpenEpisode(*bag_, expect, dest); });
}

}  // namespace detail
}  // namespace ssosil_learning
