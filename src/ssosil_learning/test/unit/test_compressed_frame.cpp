// Compressed frames are decoded only after their header's size is read: a small file that
// claims gigabytes of pixels is refused before the decoder allocates them.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "ssosil_learning/data/compressed_frame.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

std::vector<std::uint8_t> encoded(const std::string& ext, int width, int height) {
  cv::Mat bgr(height, width, CV_8UC3, cv::Scalar(10, 20, 30));
  std::vector<std::uint8_t> bytes;
  cv::imencode(ext, bgr, bytes);
  return bytes;
}

std::string refusal(const std::vector<std::uint8_t>& bytes) {
  try {
    decodeCompressedFrame(bytes.data(), bytes.size());
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

void putBigEndian(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v, int n) {
  for (int i = 0; i < n; ++i) bytes[at + i] = static_cast<std::uint8_t>(v >> (8 * (n - 1 - i)));
}

TEST(CompressedFrame, PngAndJpegFramesDecodeToTheirSize) {
  for (const std::string ext : {".png", ".jpg"}) {
    const std::vector<std::uint8_t> bytes = encoded(ext, 12, 8);
    const cv::Mat bgr = decodeCompressedFrame(bytes.data(), bytes.size());
    EXPECT_EQ(bgr.cols, 12) << ext;
    EXPECT_EQ(bgr.rows, 8) << ext;
    EXPECT_EQ(bgr.type(), CV_8UC3) << ext;
  }
}

TEST(CompressedFrame, AFrameClaimingTooManyPixelsIsRefusedBeforeDecoding) {
  std::vector<std::uint8_t> png = encoded(".png", 12, 8);
  putBigEndian(png, 16, 100000, 4);  // IHDR width
  putBigEndian(png, 20, 90000, 4);   // IHDR height: 27 GB of pixels
  EXPECT_NE(refusal(png).find("claims 100000x90000 pixels"), std::string::npos);

  std::vector<std::uint8_t> jpeg = encoded(".jpg", 12, 8);
  std::size_t sof = 2;
  while (!(jpeg[sof] == 0xff && jpeg[sof + 1] == 0xc0))
    sof += 2 + (jpeg[sof + 2] << 8 | jpeg[sof + 3]);
  putBigEndian(jpeg, sof + 5, 60000, 2);  // height
  putBigEndian(jpeg, sof + 7, 5000, 2);   // width
  EXPECT_NE(refusal(jpeg).find("claims 5000x60000 pixels"), std::string::npos);
}

TEST(CompressedFrame, AHeaderClaimingMorePixelsThanItsBytesHoldIsRefused) {
  // Within the side limit, but 12x8 pixels' bytes cannot encode 4000x4000.
  std::vector<std::uint8_t> png = encoded(".png", 12, 8);
  putBigEndian(png, 16, 4000, 4);
  putBigEndian(png, 20, 4000, 4);
  EXPECT_NE(refusal(png).find("claims 4000x4000 pixels in " + std::to_string(png.size()) +
                              " bytes, which cannot hold them"),
            std::string::npos)
      << refusal(png);
  std::vector<std::uint8_t> jpeg = encoded(".jpg", 12, 8);
  std::size_t sof = 2;
  while (!(jpeg[sof] == 0xff && jpeg[sof + 1] == 0xc0))
    sof += 2 + (jpeg[sof + 2] << 8 | jpeg[sof + 3]);
  putBigEndian(jpeg, sof + 5, 4000, 2);
  putBigEndian(jpeg, sof + 7, 4000, 2);
  EXPECT_NE(refusal(jpeg).find("claims 4000x4000 pixels in"), std::string::npos) << refusal(jpeg);
}

TEST(CompressedFrame, APngChunkClaimingMoreBytesThanTheFrameHasIsRefused) {
  // libpng would allocate and clear the chunk's claimed length before finding it short.
  std::vector<std::uint8_t> png = encoded(".png", 12, 8);
  const std::size_t second = 8 + 12 + 13;  // after the signature and IHDR
  putBigEndian(png, second, 1157627961, 4);
  const std::string why = refusal(png);
  EXPECT_NE(why.find("is a PNG image of " + std::to_string(png.size()) + " bytes, but its"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("chunk at byte 33 claims 1157627961 bytes"), std::string::npos) << why;
}

TEST(CompressedFrame, TheBestCompressedRealFramesAreStillRead) {
  // One colour over a large frame is what compresses best: the encoders' own output must pass.
  for (const std::string ext : {".png", ".jpg"}) {
    const std::vector<std::uint8_t> bytes = encoded(ext, 4096, 4096);
    const cv::Mat bgr = decodeCompressedFrame(bytes.data(), bytes.size());
    EXPECT_EQ(bgr.cols, 4096) << ext << " of " << bytes.size() << " bytes";
    EXPECT_EQ(bgr.rows, 4096) << ext;
  }
}

TEST(CompressedFrame, OtherFormatsAndJunkAreRefused) {
  EXPECT_NE(refusal(encoded(".bmp", 4, 4)).find("is neither a PNG nor a JPEG image"),
            std::string::npos);
  EXPECT_NE(refusal({}).find("is neither a PNG nor a JPEG image"), std::string::npos);
  std::vector<std::uint8_t> png = encoded(".png", 12, 8);
  png.resize(40);  // the header, not the pixels
  EXPECT_NE(refusal(png).find("cannot be decoded as a colour image"), std::string::npos);
}

}  // namespace
}  // namespace ssosil_learning
