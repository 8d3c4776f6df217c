#pragma once
// The content digest of a demo episode, recorded in EpisodeInfo::content_digest and checked by
// every reader. Each image (width and height as little-endian uint32, then the rgb8 bytes) and
// each action (the type byte, then the discrete index as int32 or the continuous values as
// float32, little-endian) is hashed with XXH3-128; the digest is XXH3-128 over the image
// hashes in bag-time order, then the action hashes in bag-time order, then both counts. The
// order is the bag's (what rosbag's View returns), not the order the recorder received them
// in; images and actions apart, so their interleaving does not matter. It detects corruption
// (bit rot, a truncated copy, an edited bag); it is not a signature against deliberate
// tampering.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <ssosil_msgs/Action.h>

namespace ssosil_demo_bag {

class EpisodeDigest {
 public:
  static constexpr const char* PREFIX = "xxh3-128:";

  // `bag_time_ns`: the message's time in the bag (ros::Time::toNSec()).
  void addImage(std::uint64_t bag_time_ns, std::uint32_t width, std::uint32_t height,
                const std::uint8_t* rgb, std::size_t bytes);
  void addAction(std::uint64_t bag_time_ns, const ssosil_msgs::Action& a);

  std::size_t numImages() const { return images_.size(); }

  // "xxh3-128:" and 32 lowercase hex digits.
  std::string text() const;

 private:
  using Hash = std::array<std::uint8_t, 16>;  // canonical (big-endian) XXH3-128
  using Item = std::pair<std::uint64_t, Hash>;

  std::vector<Item> images_;
  std::vector<Item> actions_;
};

}  // namespace ssosil_demo_bag
