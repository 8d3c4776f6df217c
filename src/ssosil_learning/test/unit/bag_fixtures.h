#pragma once

// Test helpers: tiny synthetic demo bags written with the recorder's writer
// (ssosil_demo_bag), plus knobs that break them in each way the dataset loader must refuse. Pixel
// and action values are pure functions of (seed, t, i), so tests can check loaded bytes exactly.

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
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <ssosil_demo_bag/bag_writer.h>
#include <ssosil_demo_bag/format.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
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
  // The episode info's schema (ssosil_demo_bag::InfoSchema): 3 the current (with the
  // content digest), 2 before the digest was recorded, 1 before the success rule was.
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
  std::string image_topic = ssosil_demo_bag::IMAGE_TOPIC;
  std::string action_topic = ssosil_demo_bag::ACTION_TOPIC;
  std::string status_topic = ssosil_demo_bag::STATUS_TOPIC;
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

// Frame t's pixels, as written.
inline std::vector<std::uint8_t> fixtureFrame(const FixtureEpisode& e, int t, int width) {
  std::vector<std::uint8_t> data(static_cast<std::size_t>(width) * e.height * 3);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = fixturePixel(e.seed, t, i);
  return data;
}

// Expected dataset contents of one fixture episode (frames then actions), as loaded.
inline std::vector<std::uint8_t> fixtureFrames(const FixtureEpisode& e) {
  std::vector<std::uint8_t> out;
  for (int t = 0; t <= e.steps; ++t) {
    const std::vector<std::uint8_t> frame = fixtureFrame(e, t, e.width);
    out.insert(out.end(), frame.begin(), frame.end());
  }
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

// Flips the first byte of frame t where it lies in an uncompressed bag: bit rot in a stored
// bag, which its content digest must catch.
inline void corruptFrame(const std::string& path, const FixtureEpisode& e, int t) {
  std::string bytes = readBinary(path);
  const std::vector<std::uint8_t> frame = fixtureFrame(e, t, e.width);
  const std::size_t at = bytes.find(std::string(frame.begin(), frame.end()));
  if (at == std::string::npos)
    throw std::runtime_error("frame " + std::to_string(t) + " not found");
  bytes[at] = static_cast<char>(bytes[at] ^ 0x10);
  writeBinary(path, bytes);
}

// Writes the episode through the recorder's writer (ssosil_demo_bag::BagWriter); the faults
// write what the writer is given. A bag of another writer (other topics, compressed frames)
// is written through its plain write(), as `rosbag record` would.
inline void writeDemoBag(const std::string& path, const FixtureEpisode& e) {
  namespace demo_bag = ssosil_demo_bag;
  const std::filesystem::path target(path);
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  // An uncompressed bag holds its frames as written, so corruptFrame finds them.
  demo_bag::BagWriter bag(dir, e.corrupt_image_at >= 0 ? "none" : e.compression);
  bag.open(".fixture_" + std::to_string(::getpid()));
  bag.start(64u << 20);
  const bool discrete = e.env == "pinpad";
  const std::string name = e.task_name.empty() ? "task" + std::to_string(e.task_id) : e.task_name;
  const int images = e.steps + 1 + e.extra_images;
  ros::Time last = demo_bag::EPISODE_START;
  auto writeFrame = [&](int t, const ros::Time& stamp, int width) {
    sensor_msgs::Image img;
    img.header.stamp = stamp;
    img.header.frame_id = "camera";
    img.width = width;
    img.height = e.height;
    img.encoding = e.encoding;
    img.step = width * 3;
    img.data = fixtureFrame(e, t, width);
    if (!e.compressed) {
      if (e.image_topic == demo_bag::IMAGE_TOPIC)
        bag.writeImage(stamp, img);
      else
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
    const ros::Time stamp(1.0 + 0.1 * t);  // from EPISODE_START; leading frames: 0.9, 0.8, ...
    const bool in_episode = t >= 0 && t < images;
    last = stamp;
    const int width = e.changing_size_at >= 0 && t >= e.changing_size_at ? 2 * e.width : e.width;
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
      if (e.status_topic == demo_bag::STATUS_TOPIC)
        bag.writeStatus(stamp, st);
      else
        bag.write(e.status_topic, stamp, st);
    }
    if (e.write_images) writeFrame(t, stamp, width);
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
      if (e.action_topic == demo_bag::ACTION_TOPIC)
        bag.writeAction(stamp, a);
      else
        bag.write(e.action_topic, stamp, a);
    }
  }
  if (e.write_info) {
    ssosil_msgs::EpisodeInfo info;
    info.env = e.env;
    info.task_id = e.task_id;
    info.task_name = name;
    info.seed = e.seed;
    info.success = e.success;
    info.steps = e.info_steps >= 0 ? e.info_steps : e.steps;
    info.image_width = e.width;
    info.image_height = e.height;
    info.source = "expert";
    info.max_steps = 50;
    info.success_hold_steps = e.env == "pointmass" ? e.success_hold_steps : 0;
    bag.writeInfo(last, info, static_cast<demo_bag::InfoSchema>(e.info_version));
  }
  std::filesystem::rename(bag.finalize(), target);
  if (e.corrupt_image_at >= 0) corruptFrame(path, e, e.corrupt_image_at);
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
