#include "ssosil_learning/data/compressed_frame.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

struct ImageSize {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  // The fewest bytes a file of this format needs for that many pixels: a header that claims
  // more than its file can hold is forged or cut, and the decoder would still allocate and
  // clear the whole image.
  std::uint64_t min_bytes = 0;
};

// zlib's deflate expands at most 1032-fold (a run of one byte, 258 per 2-bit code).
constexpr std::uint64_t DEFLATE_MAX_RATIO = 1032;

std::uint32_t be16(const std::uint8_t* p) { return (p[0] << 8) | p[1]; }
std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (p[1] << 16) | (p[2] << 8) | p[3];
}

// PNG: the signature, then the IHDR chunk (length, "IHDR", width, height).
std::optional<ImageSize> pngSize(const std::uint8_t* d, std::size_t n) {
  static const std::uint8_t SIGNATURE[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n < 26 || std::memcmp(d, SIGNATURE, sizeof(SIGNATURE)) != 0 ||
      std::memcmp(d + 12, "IHDR", 4) != 0)
    return std::nullopt;
  ImageSize s{be32(d + 16), be32(d + 20)};
  // Bits per pixel: the bit depth times the colour type's samples (grey, -, RGB, palette,
  // grey + alpha, -, RGBA); each row is filtered with one byte in front.
  static const std::uint64_t SAMPLES[] = {1, 1, 3, 1, 2, 1, 4};
  const std::uint64_t bits = std::uint64_t{d[24]} * (d[25] < 7 ? SAMPLES[d[25]] : 1);
  const std::uint64_t row = 1 + (std::uint64_t{s.width} * std::max<std::uint64_t>(bits, 1) + 7) / 8;
  s.min_bytes = std::uint64_t{s.height} * row / DEFLATE_MAX_RATIO;
  return s;
}

// A PNG chunk (length, type, data, CRC) whose length runs past the frame: libpng allocates
// and clears a chunk's whole claimed length before reading it (263-byte frames whose tEXt
// chunk claimed 1.1 GB: 1.4 GB resident, 24 s for one bag of them). The chunk's type and
// offset, or none.
std::optional<std::string> pngChunkPastEnd(const std::uint8_t* d, std::size_t n) {
  for (std::size_t at = 8; at + 12 <= n;) {
    const std::uint64_t length = be32(d + at);
    const std::string type(reinterpret_cast<const char*>(d + at + 4), 4);
    if (length > n - at - 12)
      return "its " + type + " chunk at byte " + std::to_string(at) + " claims " +
             std::to_string(length) + " bytes, " + std::to_string(n - at - 12) + " follow";
    if (type == "IEND") break;
    at += 12 + length;
  }
  return std::nullopt;
}

// JPEG: markers from SOI on to the first start-of-frame (SOF0-15 but DHT, JPG, DAC), which
// holds precision, height and width.
std::optional<ImageSize> jpegSize(const std::uint8_t* d, std::size_t n) {
  if (n < 4 || d[0] != 0xff || d[1] != 0xd8) return std::nullopt;
  for (std::size_t at = 2; at + 4 <= n;) {
    if (d[at] != 0xff) return std::nullopt;
    const std::uint8_t marker = d[at + 1];
    if (marker == 0xff) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd8)) {  // no length
      at += 2;
      continue;
    }
    const std::size_t length = be16(d + at + 2);
    if (marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc) {
      if (length < 7 || at + 9 > n) return std::nullopt;
      ImageSize s{be16(d + at + 7), be16(d + at + 5)};
      // Every 8x8 block of the first component takes at least one bit (its DC code), in a
      // baseline or a progressive scan.
      s.min_bytes = (std::uint64_t{(s.width + 7) / 8} * ((s.height + 7) / 8)) / 8;
      return s;
    }
    at += 2 + length;
  }
  return std::nullopt;
}

}  // namespace

cv::Mat decodeCompressedFrame(const std::uint8_t* data, std::size_t size) {
  std::optional<ImageSize> claimed = pngSize(data, size);
  if (claimed) {
    if (const std::optional<std::string> past = pngChunkPastEnd(data, size))
      throw DataError("is a PNG image of " + std::to_string(size) + " bytes, but " + *past +
                      " (cut or forged)");
  } else {
    claimed = jpegSize(data, size);
  }
  if (!claimed) throw DataError("is neither a PNG nor a JPEG image");
  const std::string pixels = std::to_string(claimed->width) + "x" + std::to_string(claimed->height);
  if (claimed->width == 0 || claimed->height == 0 || claimed->width > MAX_COMPRESSED_FRAME_SIDE ||
      claimed->height > MAX_COMPRESSED_FRAME_SIDE)
    throw DataError("claims " + pixels + " pixels (frames of 1 to " +
                    std::to_string(MAX_COMPRESSED_FRAME_SIDE) + " on a side are read)");
  if (claimed->min_bytes > size)
    throw DataError("claims " + pixels + " pixels in " + std::to_string(size) +
                    " bytes, which cannot hold them (at least " +
                    std::to_string(claimed->min_bytes) + "): a forged or cut header");
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(cv::Mat(1, static_cast<int>(size), CV_8UC1, const_cast<std::uint8_t*>(data)),
                       cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw DataError("cannot be decoded as a colour image: " + std::string(e.what()));
  }
  if (bgr.empty()) throw DataError("cannot be decoded as a colour image (" + pixels + ")");
  return bgr;
}

}  // namespace ssosil_learning
