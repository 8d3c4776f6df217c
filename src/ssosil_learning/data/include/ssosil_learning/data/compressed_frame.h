#pragma once

#include <cstddef>
#include <cstdint>

#include <opencv2/core/mat.hpp>

namespace ssosil_learning {

// Frames larger than this on a side are refused before decoding.
constexpr std::uint32_t MAX_COMPRESSED_FRAME_SIDE = 4096;

// Decodes one compressed frame (the data of a sensor_msgs/CompressedImage: PNG or JPEG, as
// image_transport's compressed transport sends) to a BGR image, as cv::imdecode does, after
// reading the size its header claims: a file of a few kilobytes can claim gigabytes of
// pixels, which the decoder would allocate. Throws DataError saying why: not PNG or JPEG,
// more than MAX_COMPRESSED_FRAME_SIDE on a side, more pixels than its bytes can encode (the
// decoder would allocate them all the same), or not decodable.
cv::Mat decodeCompressedFrame(const std::uint8_t* data, std::size_t size);

}  // namespace ssosil_learning
