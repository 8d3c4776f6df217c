#include "ssosil_demo_bag/episode_digest.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace ssosil_demo_bag {
namespace {

void putU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void putU64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::array<std::uint8_t, 16> canonical(XXH128_hash_t h) {
  XXH128_canonical_t c;
  XXH128_canonicalFromHash(&c, h);
  std::array<std::uint8_t, 16> out;
  std::memcpy(out.data(), c.digest, out.size());
  return out;
}

template <class Item>
void appendSorted(std::vector<Item> items, std::vector<std::uint8_t>& out) {
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.first < b.first; });
  for (const Item& item : items) out.insert(out.end(), item.second.begin(), item.second.end());
}

}  // namespace

void EpisodeDigest::addImage(std::uint64_t bag_time_ns, std::uint32_t width, std::uint32_t height,
                             const std::uint8_t* rgb, std::size_t bytes) {
  XXH3_state_t state;
  XXH3_128bits_reset(&state);
  std::uint8_t head[8];
  putU32(head, width);
  putU32(head + 4, height);
  XXH3_128bits_update(&state, head, sizeof(head));
  XXH3_128bits_update(&state, rgb, bytes);
  images_.emplace_back(bag_time_ns, canonical(XXH3_128bits_digest(&state)));
}

void EpisodeDigest::addAction(std::uint64_t bag_time_ns, const ssosil_msgs::Action& a) {
  std::vector<std::uint8_t> bytes{a.type};
  std::uint8_t word[4];
  if (a.type == ssosil_msgs::Action::TYPE_DISCRETE) {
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
  actions_.emplace_back(bag_time_ns, canonical(XXH3_128bits(bytes.data(), bytes.size())));
}

std::string EpisodeDigest::text() const {
  std::vector<std::uint8_t> all;
  appendSorted(images_, all);
  appendSorted(actions_, all);
  std::uint8_t counts[16];
  putU64(counts, images_.size());
  putU64(counts + 8, actions_.size());
  all.insert(all.end(), counts, counts + sizeof(counts));
  std::string out = PREFIX;
  char hex[3];
  for (std::uint8_t b : canonical(XXH3_128bits(all.data(), all.size()))) {
    std::snprintf(hex, sizeof(hex), "%02x", b);
    out += hex;
  }
  return out;
}

}  // namespace ssosil_demo_bag
