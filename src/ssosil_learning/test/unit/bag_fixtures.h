#pragma once

// Test helpers: tiny synthetic demo bags written with rosbag, laid out as the recorder writes
// them (/image, /action, /status per step; a latched /episode_info last), plus knobs that
// break them in each way the dataset loader must refuse. Pixel and action values are pure
// functions of (seed, t, i), so tests can check loaded bytes exactly.

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <ros/time.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeInfoV1.h>
#include <ssosil_msgs/EpisodeInfoV2.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/demo_bag.h>
#include <ssosil_msgs/episode_digest.h>
#include <boost/make_shared.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace ssosil_learning {
namespace test {

struct FixtureEpisode {
  std::string env = "pointmass";  // "pinpad" writes discrete actions
  int task_id = 0;
  std::string task_name;  // default: "task<id>"
  std::uint32_t seed = 0;
  bool success = true;
  int steps = 5;
  int width = 8;
  int height = 8;
  std::string encoding = "rgb8";
  std::string compression = "lz4";  // "lz4", "bz2" or "none"
  int success_hold_steps = 10;      // the success rule in the episode info
  // Episode info definition: 3 the current (with the content digest), 2 before the digest
  // was recorded, 1 before the success rule was recorded.
  int info_version = 3;

  // Faults.
  bool write_images = true;
  bool write_actions = true;
  bool write_info = true;
  bool write_status = true;
  int extra_images = 0;       // images written = steps + 1 + extra_images
  int info_steps = -1;        // steps claimed by episode_info; -1: the real count
  int nan_action_at = -1;     // this action's first value is NaN (continuous)
  int action_dim = 2;         // continuous values per action
  int corrupt_image_at = -1;  // this image's first byte differs from the one digested

  // Bags of other writers (stock `rosbag record`; write_info = false): topic names, frames
  // as PNG sensor_msgs/CompressedImage, frames without an answering action before and after
  // the episode (a latched earlier frame; the next episode's first), the status' episode.
  std::string image_topic = ssosil_msgs::demo_bag::IMAGE_TOPIC;
  std::string action_topic = ssosil_msgs::demo_bag::ACTION_TOPIC;
  std::string status_topic = ssosil_msgs::demo_bag::STATUS_TOPIC;
  bool compressed = false;
  int leading_frames = 0;
  int trailing_frames = 0;
  int changing_size_at = -1;   // this image and the later ones are twice as wide
  int second_episode_at = -1;  // the status says episode 2 from this image on
  int unanswered_at = -1;      // no action answers this image
};

inline std::uint8_t fixturePixel(std::uint32_t seed, int t, std::size_t i) {
  return static_cast<std::uint8_t>(
      (seed * 131u + static_cast<std::uint32_t>(t) * 17u + static_cast<std::uint32_t>(i) * 7u) &
      0xffu);
}

inline float fixtureAction(std::uint32_t seed, int t, int k) {
  return static_cast<float>(((seed * 7 + t * 3 + k) % 21) - 10) / 10.0f;
}

inline int fixtureDiscreteAction(std::uint32_t seed, int t) {
  return static_cast<int>((seed + static_cast<std::uint32_t>(t)) % 5);
}

// Expected dataset contents of one fixture episode (frames then actions), as loaded.
inline std::vector<std::uint8_t> fixtureFrames(const FixtureEpisode& e) {
  const std::size_t fb = static_cast<std::size_t>(e.width) * e.height * 3;
  std::vector<std::uint8_t> out;
  for (int t = 0; t <= e.steps; ++t)
    for (std::size_t i = 0; i < fb; ++i) out.push_back(fixturePixel(e.seed, t, i));
  return out;
}

inline std::vector<float> fixtureActions(const FixtureEpisode& e) {
  std::vector<float> out;
  for (int t = 0; t < e.steps; ++t) {
    if (e.env == "pinpad")
      out.push_back(static_cast<float>(fixtureDiscreteAction(e.seed, t)));
    else
      for (int k = 0; k < e.action_dim; ++k) out.push_back(fixtureAction(e.seed, t, k));
  }
  return out;
}

inline void writeDemoBag(const std::string& path, const FixtureEpisode& e) {
  rosbag::Bag bag;
  if (e.compression == "lz4")
    bag.setCompression(rosbag::compression::LZ4);
  else if (e.compression == "bz2")
    bag.setCompression(rosbag::compression::BZ2);
  else
    bag.setCompression(rosbag::compression::Uncompressed);
  bag.open(path, rosbag::bagmode::Write);
  const bool discrete = e.env == "pinpad";
  const std::string name = e.task_name.empty() ? "task" + std::to_string(e.task_id) : e.task_name;
  const int images = e.steps + 1 + e.extra_images;
  ssosil_msgs::EpisodeDigest digest;
  ros::Time last(1.0);
  auto writeFrame = [&](int t, const ros::Time& stamp, int width) {
    sensor_msgs::Image img;
    img.header.stamp = stamp;
    img.header.frame_id = "camera";
    img.width = width;
    img.height = e.height;
    img.encoding = e.encoding;
    img.step = width * 3;
    img.data.resize(static_cast<std::size_t>(width) * e.height * 3);
    for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = fixturePixel(e.seed, t, i);
    digest.addImage(stamp.toNSec(), img.width, img.height, img.data.data(), img.data.size());
    if (t == e.corrupt_image_at) img.data[0] ^= 0x10;
    if (!e.compressed) {
      bag.write(e.image_topic, stamp, img);
      return;
    }
    sensor_msgs::CompressedImage c;
    c.header = img.header;
    c.format = "rgb8; png compressed bgr8";
    cv::Mat rgb(e.height, width, CV_8UC3, img.data.data()), bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    cv::imencode(".png", bgr, c.data);
    bag.write(e.image_topic, stamp, c);
  };
  for (int t = -e.leading_frames; t < images + e.trailing_frames; ++t) {
    const ros::Time stamp(1.0 + 0.1 * t);  // leading frames: 0.9, 0.8, ...
    const bool in_episode = t >= 0 && t < images;
    last = stamp;
    const int width = e.changing_size_at >= 0 && t >= e.changing_size_at ? 2 * e.width : e.width;
    if (e.write_images) writeFrame(t, stamp, width);
    if (e.write_status) {
      ssosil_msgs::EpisodeStatus st;
      st.header.stamp = stamp;
      st.env = e.env;
      st.episode = e.second_episode_at >= 0 && t >= e.second_episode_at ? 2 : 1;
      st.task_id = e.task_id;
      st.task_name = name;
      st.seed = e.seed;
      st.step = t;
      st.done = t == e.steps;
      st.success = st.done && e.success;
      bag.write(e.status_topic, stamp, st);
    }
    if (e.write_actions && in_episode && t < e.steps && t != e.unanswered_at) {
      ssosil_msgs::Action a;
      a.header.stamp = stamp;
      a.observation_seq = t;
      if (discrete) {
        a.type = ssosil_msgs::Action::TYPE_DISCRETE;
        a.discrete = fixtureDiscreteAction(e.seed, t);
      } else {
        a.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
        for (int k = 0; k < e.action_dim; ++k) a.continuous.push_back(fixtureAction(e.seed, t, k));
        if (t == e.nan_action_at) a.continuous[0] = std::numeric_limits<float>::quiet_NaN();
      }
      digest.addAction(stamp.toNSec(), a);
      bag.write(e.action_topic, stamp, a);
    }
  }
  auto writeInfo = [&](auto info) {
    info.env = e.env;
    info.task_id = e.task_id;
    info.task_name = name;
    info.seed = e.seed;
    info.success = e.success;
    info.steps = e.info_steps >= 0 ? e.info_steps : e.steps;
    info.image_width = e.width;
    info.image_height = e.height;
    info.source = "expert";
    // A custom connection header replaces rosbag's, so it must carry the type fields too.
    // The type name is always ssosil_msgs/EpisodeInfo, as the recorder of each time wrote it.
    auto header = boost::make_shared<ros::M_string>();
    (*header)["type"] = "ssosil_msgs/EpisodeInfo";
    (*header)["md5sum"] = ros::message_traits::md5sum(info);
    (*header)["message_definition"] = ros::message_traits::definition(info);
    (*header)["latching"] = "1";
    (*header)["callerid"] = "/recorder";
    bag.write(ssosil_msgs::demo_bag::EPISODE_INFO_TOPIC, last, info, header);
  };
  auto withRule = [&](auto info) {
    info.max_steps = 50;
    info.success_hold_steps = e.env == "pointmass" ? e.success_hold_steps : 0;
    return info;
  };
  if (e.write_info && e.info_version == 1) {
    writeInfo(ssosil_msgs::EpisodeInfoV1());
  } else if (e.write_info && e.info_version == 2) {
    writeInfo(withRule(ssosil_msgs::EpisodeInfoV2()));
  } else if (e.write_info) {
    ssosil_msgs::EpisodeInfo info = withRule(ssosil_msgs::EpisodeInfo());
    info.content_digest = digest.text();
    writeInfo(info);
  }
  bag.close();
}

// Keeps the first `fraction` of a file: a bag cut off mid-write.
inline void truncateFile(const std::string& path, double fraction) {
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(size * fraction));
}

inline std::string readBinary(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

inline void writeBinary(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline void writeRandomBytes(const std::string& path, std::size_t n, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::ofstream f(path, std::ios::binary);
  for (std::size_t i = 0; i < n; ++i) f.put(static_cast<char>(rng() & 0xff));
}

// A fresh directory under the system temp dir, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "ssosil_test_XXXXXX").string();
    if (!::mkdtemp(&tmpl[0])) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace test
}  // namespace ssosil_learning
