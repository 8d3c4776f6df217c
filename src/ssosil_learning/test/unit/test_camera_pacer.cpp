// When a policy driving a robot from its camera acts: never before start, on the frame
// current at start, on the latest frame (older ones dropped and counted), at most at the
// rate, and a stopped camera reported once per outage.
#include <gtest/gtest.h>

#include "ssosil_learning/policy/camera_pacer.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

TEST(CameraPacer, ActsOnlyBetweenStartAndStop) {
  CameraPacer p(0.0, 0.5);
  p.onFrame(1.0);
  EXPECT_FALSE(p.shouldAct(1.0));  // not started
  p.start(1.1);
  EXPECT_TRUE(p.shouldAct(1.1));   // the current view, 0.1 s old
  EXPECT_FALSE(p.shouldAct(1.1));  // acted on once
  p.onFrame(1.2);
  EXPECT_TRUE(p.shouldAct(1.2));
  p.stop();
  p.onFrame(1.3);
  EXPECT_FALSE(p.shouldAct(1.3));
  EXPECT_EQ(p.acted(), 2u);
  EXPECT_EQ(p.received(), 3u);
}

TEST(CameraPacer, AFrameOlderThanTheTimeoutAtStartIsNotActedOn) {
  CameraPacer p(0.0, 0.5);
  p.onFrame(1.0);
  p.start(2.0);
  EXPECT_FALSE(p.shouldAct(2.0));
  p.onFrame(2.1);
  EXPECT_TRUE(p.shouldAct(2.1));
}

TEST(CameraPacer, FramesFasterThanTheModelActsAreDroppedAndCounted) {
  CameraPacer p(0.0, 0.5);
  p.start(0.0);
  for (int i = 0; i < 10; ++i) p.onFrame(0.01 * i);  // ten frames before it could act
  EXPECT_TRUE(p.shouldAct(0.1));
  EXPECT_FALSE(p.shouldAct(0.1));
  EXPECT_EQ(p.dropped(), 9u);
  EXPECT_EQ(p.acted(), 1u);
}

TEST(CameraPacer, RateLimitsActionsAndDropsTheFramesBetween) {
  CameraPacer p(10.0, 0.5);  // at most every 0.1 s
  p.start(0.0);
  int acts = 0;
  for (int i = 0; i <= 100; ++i) {  // 100 Hz camera for 1 s
    const double t = 0.01 * i + 0.001;
    p.onFrame(t);
    acts += p.shouldAct(t) ? 1 : 0;
  }
  EXPECT_EQ(acts, 11);  // the first frames after t = 0, 0.1, ..., 1.0
  EXPECT_EQ(p.dropped() + p.acted(), 101u);
}

TEST(CameraPacer, AStoppedCameraIsReportedOncePerOutage) {
  CameraPacer p(0.0, 0.5);
  p.start(0.0);
  EXPECT_FALSE(p.framesLost(0.4));
  EXPECT_TRUE(p.framesLost(0.5));  // no frame since the start
  EXPECT_FALSE(p.framesLost(0.9));
  EXPECT_TRUE(p.lost());
  p.onFrame(1.0);
  EXPECT_FALSE(p.lost());
  EXPECT_FALSE(p.framesLost(1.4));
  EXPECT_TRUE(p.framesLost(1.6));
  p.stop();
  EXPECT_FALSE(p.framesLost(5.0));  // not driving: nothing to stop
}

TEST(CameraPacer, LatencyPercentilesCoverTheLastThousandActions) {
  CameraPacer p(0.0, 0.5);
  EXPECT_EQ(p.latencyPercentile(0.99), 0.0);
  for (int i = 1; i <= 100; ++i) p.recordLatency(0.001 * i);
  EXPECT_DOUBLE_EQ(p.latencyPercentile(0.5), 0.050);
  EXPECT_DOUBLE_EQ(p.latencyPercentile(0.99), 0.099);
  EXPECT_DOUBLE_EQ(p.latencyPercentile(1.0), 0.100);
  for (int i = 0; i < 1000; ++i) p.recordLatency(0.002);  // the old ones leave the window
  EXPECT_DOUBLE_EQ(p.latencyPercentile(1.0), 0.002);
}

TEST(CameraPacer, BadSettingsAreRefused) {
  EXPECT_THROW(CameraPacer(-1.0, 0.5), ConfigError);
  EXPECT_THROW(CameraPacer(10.0, 0.0), ConfigError);
}

}  // namespace
}  // namespace ssosil_learning
