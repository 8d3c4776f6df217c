// DemoGatherer (ROS glue, no master): assembling a demo played on topics.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "ssosil_learning/ros_glue/demo_gatherer.h"

using ssosil_learning::DemoGatherer;

namespace {

sensor_msgs::Image frame(double stamp, std::uint8_t value, int size = 4,
                         const std::string& encoding = "rgb8") {
  sensor_msgs::Image m;
  m.header.stamp = ros::Time(stamp);
  m.width = m.height = size;
  m.encoding = encoding;
  m.step = size * 3;
  m.data.assign(static_cast<std::size_t>(size) * size * 3, value);
  return m;
}

ssosil_msgs::EpisodeInfo info(int steps, int size = 4) {
  ssosil_msgs::EpisodeInfo i;
  i.env = "pointmass";
  i.task_id = 3;
  i.task_name = "go to the yellow cube";
  i.seed = 77;
  i.steps = steps;
  i.image_width = i.image_height = size;
  return i;
}

}  // namespace

TEST(DemoGatherer, CompletesWhenTheInfoFollowsItsFrames) {
  DemoGatherer g("topic /demo", 2.0, 1.0);
  for (int t = 0; t < 4; ++t) EXPECT_FALSE(g.addImage(frame(1.0 + 0.1 * t, t), 10.0 + 0.01 * t));
  const auto out = g.addInfo(info(3), 10.1);
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->error.empty()) << out->error;
  EXPECT_EQ(out->demo.num_frames, 4);
  EXPECT_EQ(out->demo.expected_frames, 4);
  EXPECT_EQ(out->demo.env, "pointmass");
  EXPECT_EQ(out->demo.task_id, 3);
  EXPECT_EQ(out->demo.seed, 77u);
  ASSERT_EQ(out->demo.frames.size(), 4u * 48u);
  EXPECT_EQ(out->demo.frames[3 * 48], 3);
  EXPECT_EQ(out->demo.source, "topic /demo");
  EXPECT_EQ(g.framesGathered(), 0u);
  // The latched info delivered again (no frames) is no demo.
  EXPECT_FALSE(g.addInfo(info(3), 10.2));
}

TEST(DemoGatherer, WaitsForFramesThatArriveAfterTheInfo) {
  DemoGatherer g("topic /demo", 2.0, 1.0);
  g.addImage(frame(1.0, 0), 10.0);
  g.addImage(frame(1.1, 1), 10.0);
  EXPECT_FALSE(g.addInfo(info(2), 10.0));
  EXPECT_TRUE(g.waitingForFrames());
  const auto out = g.addImage(frame(1.2, 2), 10.05);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->demo.num_frames, 3);
}

TEST(DemoGatherer, DeliversAShortDemoAfterTheTimeoutForTheRunnerToRefuse) {
  DemoGatherer g("topic /demo", 2.0, 1.0);
  g.addImage(frame(1.0, 0), 10.0);
  g.addImage(frame(1.1, 1), 10.0);
  EXPECT_FALSE(g.addInfo(info(5), 10.0));
  EXPECT_FALSE(g.poll(10.5));
  const auto out = g.poll(11.2);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->demo.num_frames, 2);
  EXPECT_EQ(out->demo.expected_frames, 6);  // PolicyRunner refuses it as truncated
}

TEST(DemoGatherer, StartsAgainWhenStampsGoBackOrAfterAPause) {
  DemoGatherer g("topic /demo", 2.0, 1.0);
  g.addImage(frame(1.0, 9), 10.0);
  g.addImage(frame(1.1, 9), 10.0);
  // The bag played again from its start: stamps go back.
  g.addImage(frame(1.0, 0), 10.5);
  EXPECT_EQ(g.framesGathered(), 1u);
  // A pause longer than the gap: a new demo.
  g.addImage(frame(5.0, 1), 20.0);
  EXPECT_EQ(g.framesGathered(), 1u);
  g.addImage(frame(5.1, 2), 20.01);
  const auto out = g.addInfo(info(1), 20.02);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->demo.num_frames, 2);
  EXPECT_EQ(out->demo.frames[0], 1);
}

TEST(DemoGatherer, RefusesFramesThatAreNotColourOrDoNotMatchTheInfo) {
  DemoGatherer g("topic /demo", 2.0, 1.0);
  g.addImage(frame(1.0, 0, 4, "mono8"), 10.0);
  g.addImage(frame(1.1, 0, 4, "mono8"), 10.0);
  auto out = g.addInfo(info(1), 10.0);
  ASSERT_TRUE(out);
  EXPECT_NE(out->error.find("encoding 'mono8', expected a colour image"), std::string::npos)
      << out->error;

  g.addImage(frame(2.0, 0), 11.0);
  g.addImage(frame(2.1, 0), 11.0);
  out = g.addInfo(info(1, 8), 11.0);
  ASSERT_TRUE(out);
  EXPECT_NE(out->error.find("8x8"), std::string::npos) << out->error;
}

TEST(DemoGatherer, ADemoWithoutInfoEndsWhenItsFramesStopOrOnFinish) {
  DemoGatherer g("topic /demo", 2.0, 1.0);
  for (int t = 0; t < 3; ++t) EXPECT_FALSE(g.addImage(frame(1.0 + 0.1 * t, t), 10.0 + 0.1 * t));
  EXPECT_FALSE(g.poll(11.0));  // 0.8 s after the last frame: may go on
  const auto out = g.poll(12.5);
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->error.empty()) << out->error;
  EXPECT_EQ(out->demo.num_frames, 3);
  EXPECT_EQ(out->demo.expected_frames, -1);
  EXPECT_EQ(out->demo.env, "");
  EXPECT_EQ(out->demo.task_id, -1);
  EXPECT_FALSE(g.poll(20.0));  // delivered once

  EXPECT_FALSE(g.finish());  // nothing gathered
  g.addImage(frame(3.0, 7), 30.0);
  g.addImage(frame(3.1, 8), 30.1);
  const auto now = g.finish();
  ASSERT_TRUE(now);
  EXPECT_EQ(now->demo.num_frames, 2);
  EXPECT_EQ(now->demo.frames[0], 7);
}

TEST(DemoGatherer, ConvertsColourEncodingsAndDecodesCompressedFrames) {
  DemoGatherer g("topic /demo", 2.0, 1.0);
  sensor_msgs::Image bgr = frame(1.0, 0, 2, "bgr8");
  for (std::size_t p = 0; p < bgr.data.size(); p += 3) {
    bgr.data[p] = 10;      // blue
    bgr.data[p + 2] = 30;  // red
  }
  g.addImage(bgr, 10.0);
  sensor_msgs::CompressedImage png;
  png.header.stamp = ros::Time(1.1);
  png.format = "bgr8; png compressed bgr8";
  const cv::Mat pixels(2, 2, CV_8UC3, cv::Scalar(10, 20, 30));  // B, G, R
  cv::imencode(".png", pixels, png.data);
  g.addCompressedImage(png, 10.1);
  const auto out = g.finish();
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->error.empty()) << out->error;
  ASSERT_EQ(out->demo.num_frames, 2);
  ASSERT_EQ(out->demo.frames.size(), 2u * 12u);
  for (int f = 0; f < 2; ++f) {
    EXPECT_EQ(out->demo.frames[f * 12 + 0], 30) << "frame " << f << ": red first";
    EXPECT_EQ(out->demo.frames[f * 12 + 2], 10) << "frame " << f;
  }
  sensor_msgs::CompressedImage junk = png;
  junk.data.assign(10, 0);
  junk.header.stamp = ros::Time(1.2);
  g.addImage(frame(1.15, 0, 2), 10.2);
  g.addCompressedImage(junk, 10.2);
  const auto bad = g.finish();
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->error.find("is neither a PNG nor a JPEG image"), std::string::npos) << bad->error;
}
