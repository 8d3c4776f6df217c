#pragma once

// The pieces every episode reader shares: frames read without copying (ImageView), converted
// to rgb8; actions validated; the checks an episode passes whatever wrote its bag.

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <ros/time.h>
#include <rosbag/message_instance.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>

#include "ssosil_learning/data/bag_reader.h"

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

inline std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// One frame as read, before it is copied: a raw image (pixels in rosbag's buffer) or a
// compressed one decoded to BGR.
struct FrameRead {
  ros::Time stamp;
  int width = 0;
  int height = 0;
  cv::Mat pixels;  // wraps the raw data or holds the decoded image
  int to_rgb = -1;
};

// Frame `index` of `m` (a sensor_msgs/CompressedImage where `compressed`); throws DataError.
FrameRead readFrame(const rosbag::MessageInstance& m, bool compressed, int index);
// Copies a frame to `to` (width * height * 3 bytes) as packed rgb8.
void copyRgb(const FrameRead& f, std::uint8_t* to);

// One action's values, validated.
struct ActionRead {
  bool discrete = false;
  int dim = 0;
  std::vector<float> values;
};

ActionRead readAction(const ssosil_msgs::Action& act, int index);
// Appends one action's values; every action of an episode has the first one's type.
void appendAction(EpisodeContents& out, const ActionRead& a);
// What a recorded sim status says of its episode (a stand-in's or a rollout's bag).
void takeStatus(EpisodeInfoFields& info, const ssosil_msgs::EpisodeStatus& status);
// Size of the first frame against the dataset, or a later frame against the first.
void checkFrameSize(EpisodeContents& out, const FrameRead& f, const EpisodeExpectation& expect);
// The checks every episode passes after it was read, whatever wrote the bag.
void checkEpisode(const EpisodeContents& out, const EpisodeExpectation& expect);

}  // namespace detail
}  // namespace ssosil_learning
