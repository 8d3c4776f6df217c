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

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#define XXH_INLINE_ALL
#include <xxhash.h>

#include <ssosil_msgs/Action.h>

namespace ssosil_msgs {

class EpisodeDigest {
 public:
  static constexpr const char* PREFIX = "xxh3-128:";

  // `bag_time_ns`: the message's time in the bag (ros::Time::toNSec()).
  void addImage(std::uint64_t bag_time_ns, std::uint32_t width, std::uint32_t height,
                const std::uint8_t* rgb, std::size_t bytes) {
    XXH3_state_t state;
    XXH3_128bits_reset(&state);
    std::uint8_t head[8];
    putU32(head, width);
    putU32(head + 4, height);
    XXH3_128bits_update(&state, head, sizeof(head));
    XXH3_128bits_update(&state, rgb, bytes);
    images_.emplace_back(bag_time_ns, XXH3_128bits_digest(&state));
  }

  void addAction(std::uint64_t bag_time_ns, const Action& a) {
    std::vector<std::uint8_t> bytes{a.type};
    std::uint8_t word[4];
    if (a.type == Action::TYPE_DISCRETE) {
      putU32(word, static_cast<std::uint32_t>(a.discrete));
      bytes.insert(bytes.end(), word, word + 4);
    } else {
      for (float v : a.continuous) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof(bits));
        putU32(word, bits);
        bytes.insert(bytes.end(), word, word + 4);
      }
    }
    actions_.emplace_back(bag_time_ns, XXH3_128bits(bytes.data(), bytes.size()));
  }

  std::size_t numImages() const { return images_.size(); }

  // "xxh3-128:" and 32 lowercase hex digits.
  std::string text() const {
    std::vector<std::uint8_t> all;
    appendSorted(images_, all);
    appendSorted(actions_, all);
    std::uint8_t counts[16];
    putU64(counts, images_.size());
    putU64(counts + 8, actions_.size());
    all.insert(all.end(), counts, counts + sizeof(counts));
    XXH128_canonical_t total;
    XXH128_canonicalFromHash(&total, XXH3_128bits(all.data(), all.size()));
    std::string out = PREFIX;
    char hex[3];
    for (unsigned char b : total.digest) {
      std::snprintf(hex, sizeof(hex), "%02x", b);
      out += hex;
    }
    return out;
  }

 private:
  using Item = std::pair<std::uint64_t, XXH128_hash_t>;

  static void appendSorted(std::vector<Item> items, std::vector<std::uint8_t>& out) {
    std::stable_sort(items.begin(), items.end(),
                     [](const Item& a, const Item& b) { return a.first < b.first; });
    for (const Item& item : items) {
      XXH128_canonical_t c;
      XXH128_canonicalFromHash(&c, item.second);
      out.insert(out.end(), c.digest, c.digest + sizeof(c.digest));
    }
  }
  static void putU32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  static void putU64(std::uint8_t* p, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
  }

  std::vector<Item> images_;
  std::vector<Item> actions_;
};

}  // namespace ssosil_msgs
