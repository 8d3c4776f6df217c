// Bags our recorder did not write: stock `rosbag record` of the sim's topics, camera bags.
// The loader pairs frames and actions by stamp, takes env and task from a status topic,
// and refuses what it cannot read with the reason.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

using test::FixtureEpisode;
using test::TempDir;
using test::writeDemoBag;

// A stock `rosbag record /sim/image /sim/action /sim/status` of one episode.
FixtureEpisode recorded(std::uint32_t seed, int task, int steps) {
  FixtureEpisode e;
  e.seed = seed;
  e.task_id = task;
  e.steps = steps;
  e.write_info = false;
  e.image_topic = "/sim/image";
  e.action_topic = "/sim/action";
  e.status_topic = "/sim/status";
  return e;
}

std::string loadError(const std::string& dir, const DatasetLoadOptions& o = {}) {
  try {
    DemoDataset::load(dir, o);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

void expectEpisode(const DemoDataset& ds, std::size_t i, const FixtureEpisode& e) {
  const auto frames = test::fixtureFrames(e);
  const auto actions = test::fixtureActions(e);
  ASSERT_EQ(ds.episode(i).num_frames, e.steps + 1);
  EXPECT_EQ(0, std::memcmp(ds.frame(i, 0), frames.data(), frames.size()));
  for (int t = 0; t < e.steps; ++t)
    for (int k = 0; k < ds.actionDim(); ++k)
      EXPECT_FLOAT_EQ(ds.action(i, t)[k], actions[t * ds.actionDim() + k]) << t;
}

TEST(ForeignBag, StockRecordOfTheSimIsAnUnverifiedEpisodeWithItsStatusTask) {
  TempDir dir;
  FixtureEpisode e = recorded(4, 3, 6);
  e.leading_frames = 1;   // the latched frame of the state before the reset
  e.trailing_frames = 1;  // a frame after the episode's last, no action
  writeDemoBag(dir.file("rec.bag"), e);
  writeDemoBag(dir.file("ours.bag"), [] {
    FixtureEpisode o;
    o.seed = 1;
    o.task_id = 2;
    return o;
  }());
  const DemoDataset ds = DemoDataset::load(dir.path());
  ASSERT_EQ(ds.numEpisodes(), 2u);
  EXPECT_EQ(ds.env(), "pointmass");
  EXPECT_EQ(ds.episode(1).file, "rec.bag");
  expectEpisode(ds, 1, e);
  EXPECT_FALSE(ds.episode(1).verified);
  EXPECT_TRUE(ds.episode(0).verified);
  const auto truth = readEpisodeTruth(ds);
  EXPECT_EQ(truth[1].task_id, 3);
  EXPECT_EQ(truth[1].task_name, "task3");
  EXPECT_EQ(truth[1].source, "rosbag record");
  EXPECT_EQ(truth[1].topics, "/sim/image, /sim/action, /sim/status");
  EXPECT_EQ(truth[0].topics, "");
}

TEST(ForeignBag, WithoutStatusTheTaskIsUnknownAndTheDemoUnlabelled) {
  TempDir dir;
  for (std::uint32_t s = 0; s < 4; ++s) {
    FixtureEpisode o;
    o.seed = s;
    o.task_id = static_cast<int>(s % 2);
    writeDemoBag(dir.file("ours" + std::to_string(s) + ".bag"), o);
  }
  FixtureEpisode e = recorded(9, 1, 5);
  e.write_status = false;
  e.env = "pinpad";
  writeDemoBag(dir.file("teleop_pinpad.bag"), e);
  // Alone it is a pinpad demo (the action type tells the env) of unknown task.
  {
    DatasetLoadOptions only;
    only.only_files = {"teleop_pinpad.bag"};
    const DemoDataset ds = DemoDataset::load(dir.path(), only);
    EXPECT_EQ(ds.env(), "pinpad");
    EXPECT_TRUE(ds.discreteActions());
    expectEpisode(ds, 0, e);
    EXPECT_EQ(readEpisodeTruth(ds)[0].task_id, -1);
  }
  // Beside pointmass bags it is another dataset.
  const std::string mixed = loadError(dir.path());
  EXPECT_NE(mixed.find("env 'pinpad' differs from the dataset's 'pointmass'"), std::string::npos)
      << mixed;
  std::filesystem::remove(dir.file("teleop_pinpad.bag"));
  e.env = "pointmass";
  writeDemoBag(dir.file("teleop.bag"), e);
  const DemoDataset ds = DemoDataset::load(dir.path());
  ASSERT_EQ(ds.numEpisodes(), 5u);
  const std::vector<int> tasks = readTrueTasks(ds);
  EXPECT_EQ(tasks[ds.findEpisode("teleop.bag")], -1);
  SplitOptions split;
  split.validation_fraction = 0.0;
  split.held_out_tasks = {2, 3, 4, 5, 6, 7, 8, 9};
  const LabelSet labels = makeSplit(ds, tasks, 10, split);
  EXPECT_EQ(labels.unlabelled, std::vector<std::string>{"teleop.bag"});
  EXPECT_EQ(labels.labelled.size(), 4u);
}

TEST(ForeignBag, ImageTopicIsFoundOrChosen) {
  TempDir dir;
  FixtureEpisode e = recorded(2, 0, 4);
  e.image_topic = "/camera/rgb/image_raw";
  writeDemoBag(dir.file("cam.bag"), e);
  expectEpisode(DemoDataset::load(dir.path()), 0, e);
  // A second image topic: the choice is the user's.
  {
    rosbag::Bag bag(dir.file("cam.bag"), rosbag::bagmode::Append);
    sensor_msgs::Image depth;
    depth.header.stamp = ros::Time(1.0);
    depth.encoding = "rgb8";
    bag.write("/camera/depth/image", ros::Time(1.0), depth);
  }
  const std::string two = loadError(dir.path());
  EXPECT_NE(two.find("2 image topics (/camera/depth/image, /camera/rgb/image_raw): choose one"),
            std::string::npos)
      << two;
  DatasetLoadOptions chosen;
  chosen.topics.image = "/camera/rgb/image_raw";
  expectEpisode(DemoDataset::load(dir.path(), chosen), 0, e);
  chosen.topics.image = "/nope";
  EXPECT_NE(loadError(dir.path(), chosen).find("no topic /nope (image topics: "),
            std::string::npos);
}

TEST(ForeignBag, ConvertsColourEncodingsAndCompressedFrames) {
  TempDir dir;
  FixtureEpisode e = recorded(5, 0, 3);
  e.compressed = true;  // PNG: lossless
  writeDemoBag(dir.file("png.bag"), e);
  expectEpisode(DemoDataset::load(dir.path()), 0, e);

  TempDir bgr_dir;
  FixtureEpisode b = recorded(5, 0, 3);
  b.encoding = "bgr8";
  writeDemoBag(bgr_dir.file("bgr.bag"), b);
  const DemoDataset ds = DemoDataset::load(bgr_dir.path());
  const auto want = test::fixtureFrames(b);  // written as BGR: read back with R and B swapped
  for (std::size_t p = 0; p < want.size(); p += 3) {
    EXPECT_EQ(ds.frame(0, 0)[p], want[p + 2]);
    EXPECT_EQ(ds.frame(0, 0)[p + 1], want[p + 1]);
  }
}

TEST(ForeignBag, FramesOnlyConditionButDoNotTrain) {
  TempDir dir;
  FixtureEpisode e = recorded(6, 2, 5);
  e.write_actions = false;
  writeDemoBag(dir.file("frames.bag"), e);
  EXPECT_NE(loadError(dir.path()).find("no ssosil_msgs/Action topic"), std::string::npos);
  DatasetLoadOptions demo;
  demo.require_actions = false;
  const DemoDataset ds = DemoDataset::load(dir.path(), demo);
  ASSERT_EQ(ds.numEpisodes(), 1u);
  EXPECT_EQ(ds.episode(0).num_frames, 6);
  const auto frames = test::fixtureFrames(e);
  EXPECT_EQ(0, std::memcmp(ds.frame(0, 0), frames.data(), frames.size()));
}

struct ForeignCase {
  const char* name;
  std::function<void(FixtureEpisode&)> change;
  const char* problem;
};

class BadForeignBag : public ::testing::TestWithParam<ForeignCase> {};

TEST_P(BadForeignBag, IsRefusedWithTheReason) {
  TempDir dir;
  FixtureEpisode e = recorded(3, 1, 6);
  GetParam().change(e);
  writeDemoBag(dir.file("bad.bag"), e);
  const std::string msg = loadError(dir.path());
  EXPECT_NE(msg.find(dir.file("bad.bag") + ": "), std::string::npos) << msg;
  EXPECT_NE(msg.find(GetParam().problem), std::string::npos) << msg;
}

const ForeignCase FOREIGN_CASES[] = {
    {"no_image_topic", [](FixtureEpisode& e) { e.write_images = false; },
     "no image topic (sensor_msgs/Image or sensor_msgs/CompressedImage); topics: /sim/action, "
     "/sim/status"},
    {"grey", [](FixtureEpisode& e) { e.encoding = "mono8"; }, "encoding 'mono8'"},
    {"changing_size", [](FixtureEpisode& e) { e.changing_size_at = 3; },
     "image 3 is 16x8, image 0 is 8x8"},
    {"two_episodes", [](FixtureEpisode& e) { e.second_episode_at = 4; },
     "frames of episodes 1 and 2 (by /sim/status): record one episode per bag"},
    {"lost_action", [](FixtureEpisode& e) { e.unanswered_at = 2; },
     "image 3 is answered by an action, image 2 before it was not"},
    {"nan_action", [](FixtureEpisode& e) { e.nan_action_at = 1; }, "action 1 has a NaN"},
};

INSTANTIATE_TEST_SUITE_P(AllProblems, BadForeignBag, ::testing::ValuesIn(FOREIGN_CASES),
                         [](const ::testing::TestParamInfo<ForeignCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(ForeignBag, EmptyAndTruncatedBagsAreRefused) {
  TempDir dir;
  { rosbag::Bag bag(dir.file("empty.bag"), rosbag::bagmode::Write); }
  EXPECT_NE(loadError(dir.path()).find("no image topic"), std::string::npos);
  std::filesystem::remove(dir.file("empty.bag"));
  writeDemoBag(dir.file("cut.bag"), recorded(1, 1, 30));
  test::truncateFile(dir.file("cut.bag"), 0.5);
  EXPECT_NE(loadError(dir.path()).find("cannot read bag"), std::string::npos);
}

}  // namespace
}  // namespace ssosil_learning
