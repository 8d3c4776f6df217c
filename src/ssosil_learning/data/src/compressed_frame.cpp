#include "ssosil_learning/data/compressed_frame.h"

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
};

std::uint32_t be16(const std::uint8_t* p) { return (p[0] << 8) | p[1]; }
std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (p[1] << 16) | (p[2] << 8) | p[3];
}

// PNG: the signature, then the IHDR chunk (length, "IHDR", width, height).
std::optional<ImageSize> pngSize(const std::uint8_t* d, std::size_t n) {
  static const std::uint8_t SIGNATURE[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n < 24 || std::memcmp(d, SIGNATURE, sizeof(SIGNATURE)) != 0 ||
      std::memcmp(d + 12, "IHDR", 4) != 0)
    return std::nullopt;
  return ImageSize{be32(d + 16), be32(d + 20)};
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
      return ImageSize{be16(d + at + 7), be16(d + at + 5)};
    }
    at += 2 + length;
  }
  return std::nullopt;
}

}  // namespace

cv::Mat decodeCompressedFrame(const std::uint8_t* data, std::size_t size) {
  std::optional<ImageSize> claimed = pngSize(data, size);
  if (!claimed) claimed = jpegSize(data, size);
  if (!claimed) throw DataError("is neither a PNG nor a JPEG image");
  const std::string pixels = std::to_string(claimed->width) + "x" + std::to_string(claimed->height);
  if (claimed->width == 0 || claimed->height == 0 || claimed->width > MAX_COMPRESSED_FRAME_SIDE ||
      claimed->height > MAX_COMPRESSED_FRAME_SIDE)
    throw DataError("claims " + pixels + " pixels (frames of 1 to " +
                    std::to_string(MAX_COMPRESSED_FRAME_SIDE) + " on a side are read)");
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
