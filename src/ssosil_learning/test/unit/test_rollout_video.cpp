// Rollout videos of the evaluation: what is written, read back with OpenCV's decoder; which
// trials get one; their names; the settings that are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include <opencv2/videoio.hpp>

#include "bag_fixtures.h"
#include "ssosil_learning/eval/evaluation.h"
#include "ssosil_learning/eval/rollout_video.h"
#include "ssosil_learning/util/errors.h"

using namespace ssosil_learning;
namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> frame(int w, int h, std::uint8_t value) {
  return std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3, value);
}

}  // namespace

TEST(RolloutVideo, WritesDemoBesideRolloutAsLongAsTheLonger) {
  test::TempDir tmp;
  RolloutVideo video(64, 64);
  for (int t = 0; t < 5; ++t) video.addDemoFrame(frame(64, 64, 40 * t).data());
  for (int t = 0; t < 12; ++t) video.addFrame(frame(64, 64, 20 * t).data());
  EXPECT_EQ(video.numFrames(), 12);
  const std::string path = tmp.file("videos/train_seed0_trial000_task01_success.webm");
  video.write(path, "task 1: success at step 9", 10.0);
  ASSERT_TRUE(fs::is_regular_file(path));
  EXPECT_FALSE(fs::exists(path + ".part.webm"));
  cv::VideoCapture in(path);
  ASSERT_TRUE(in.isOpened());
  // 64 px scaled by 3 to 192, two panels side by side, a caption strip below.
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_WIDTH), 2 * 192);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_HEIGHT), 192 + 22);
  int frames = 0;
  cv::Mat m;
  while (in.read(m)) ++frames;
  EXPECT_EQ(frames, 12);
}

TEST(RolloutVideo, WithoutDemoOrFramesOrAPlaceToWrite) {
  test::TempDir tmp;
  RolloutVideo video(10, 10);
  EXPECT_THROW(video.write(tmp.file("v.webm"), "x", 10.0), DataError) << "no frames";
  video.addFrame(frame(10, 10, 200).data());
  EXPECT_EQ(video.numDemoFrames(), 0);
  video.write(tmp.file("v.webm"), "random policy", 10.0);  // dark "no demo" panel
  EXPECT_TRUE(fs::is_regular_file(tmp.file("v.webm")));
  // A file where the folder should be.
  { std::ofstream(tmp.file("blocked")) << "x"; }
  EXPECT_THROW(video.write(tmp.file("blocked/v.webm"), "x", 10.0), DataError);
  EXPECT_THROW(RolloutVideo(0, 10), DataError);
}

TEST(RolloutVideo, QuotaTakesTheFirstOfEachOutcomePerGroup) {
  VideoQuota q(1);
  EXPECT_TRUE(q.open("train"));
  EXPECT_TRUE(q.take("train", true));
  EXPECT_TRUE(q.open("train")) << "a failure is still wanted";
  EXPECT_FALSE(q.take("train", true));
  EXPECT_TRUE(q.take("train", false));
  EXPECT_FALSE(q.open("train"));
  EXPECT_TRUE(q.open("held_out"));
  VideoQuota none(0);
  EXPECT_FALSE(none.open("train"));
  EXPECT_FALSE(none.take("train", true));
}

TEST(RolloutVideo, NamesSayGroupSeedTrialTaskAndOutcome) {
  EvalTrial t;
  t.group = "held_out";
  t.seed = 2;
  t.index = 7;
  t.task_id = 9;
  EXPECT_EQ(videoFileName(t, false), "held_out_seed2_trial007_task09_failure.webm");
  EXPECT_EQ(videoFileName(t, true), "held_out_seed2_trial007_task09_success.webm");
}

TEST(RolloutVideo, EvalRefusesNegativeOrTooManyVideos) {
  EvalConfig c;
  c.checkpoints = {"ck"};
  c.dataset_dir = "/d";
  c.labels_file = "/d/labels.yaml";
  c.out_dir = "/o";
  c.trials = 4;
  c.videos = 4;
  EXPECT_NO_THROW(c.validate());
  c.videos = -1;
  EXPECT_THROW(c.validate(), ConfigError);
  c.videos = 5;
  try {
    c.validate();
    FAIL() << "videos > trials accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the trials per group"), std::string::npos);
  }
}
