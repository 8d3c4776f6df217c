// System test of collect.launch: the expert drives the sim, the recorder writes one
// complete, readable, lz4-compressed bag per episode plus index.csv.
#include <dirent.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_testing/node_test.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <ssosil_demo_bag/format.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/CollectionSummary.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>

#include "system_test_files.h"

namespace {

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) names.push_back(e->d_name);
    closedir(d);
  }
  return names;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> bagsIn(const std::string& dir) {
  std::vector<std::string> bags;
  for (const auto& n : listDir(dir))
    if (endsWith(n, ".bag")) bags.push_back(n);
  return bags;
}

using ssosil_test::lineCount;

// The executed and the clean expert actions as the sim's topics carry them (from the moment
// this node subscribed; earlier episodes are simply not compared). A bag's clock starts with
// its episode, so the live stamp only says which episode (seed, from the status of that
// stamp) an action answered; observation_seq says which step.
struct ActionLog {
  using Key = std::pair<std::uint32_t, std::uint32_t>;  // seed, observation_seq
  std::mutex mutex;
  std::map<ros::Time, std::uint32_t> seed_at;
  std::vector<ssosil_msgs::Action> applied, expert;
  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    seed_at[m->header.stamp] = m->seed;
  }
  void onApplied(const ssosil_msgs::Action::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    applied.push_back(*m);
  }
  void onExpert(const ssosil_msgs::Action::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex);
    expert.push_back(*m);
  }
  // Call with `mutex` held.
  std::map<Key, std::vector<float>> bySeedAndStep(
      const std::vector<ssosil_msgs::Action>& actions) const {
    std::map<Key, std::vector<float>> out;
    for (const ssosil_msgs::Action& a : actions) {
      const auto seed = seed_at.find(a.header.stamp);
      if (seed != seed_at.end()) out[{seed->second, a.observation_seq}] = a.continuous;
    }
    return out;
  }
};
ActionLog action_log;

class CollectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    ASSERT_TRUE(pnh.getParam("out_dir", out_dir_));
    ASSERT_TRUE(pnh.getParam("expected_bags", expected_));
    ASSERT_TRUE(pnh.getParam("env", env_));
    pnh.param("env_name", env_name_, env_);
    pnh.param("dart_noise", dart_noise_, 0.0);
    image_size_ = env_ == "pinpad" ? 16u : 64u;
    // Collection runs on its own; the collector announces (latched) when its episodes are
    // recorded, well within rostest's limit even for a collection that must retry.
    static std::optional<ssosil_msgs::CollectionSummary> summary;
    static std::string why;
    if (!summary) {
      ssosil_msgs::CollectionSummary s;
      why = ssosil_test::waitForCollection("sim", 90.0, &s);
      ASSERT_EQ(why.find("hangs"), std::string::npos) << why;
      summary = s;
    }
    summary_ = *summary;
    collection_error_ = why;
  }
  ssosil_msgs::CollectionSummary summary_;
  std::string collection_error_;  // waitForCollection's verdict: the lost episodes, if any
  std::string out_dir_;
  std::string env_;
  std::string env_name_;  // what the bags record: env_, or a scene file's name
  unsigned image_size_ = 0;
  int expected_ = 0;
  double dart_noise_ = 0.0;
};

TEST_F(CollectTest, CollectorLosesNoEpisode) {
  EXPECT_EQ(summary_.failed, 0u) << collection_error_;
  EXPECT_EQ(static_cast<int>(summary_.recorded), expected_);
  EXPECT_EQ(summary_.failed_episodes.size(), summary_.failed);
  EXPECT_EQ(summary_.retried_episodes.size(), summary_.retried);
  for (const std::string& r : summary_.retried_episodes) std::cout << "retried " << r << "\n";
}

TEST_F(CollectTest, WritesOneCompleteBagPerEpisode) {
  const std::vector<std::string> bags = bagsIn(out_dir_);
  ASSERT_EQ(static_cast<int>(bags.size()), expected_);
  EXPECT_EQ(lineCount(out_dir_ + "/index.csv"), expected_ + 1);
  for (const auto& n : listDir(out_dir_)) EXPECT_FALSE(endsWith(n, ".active")) << n;

  int successes = 0;
  for (const std::string& name : bags) {
    rosbag::Bag bag(out_dir_ + "/" + name, rosbag::bagmode::Read);
    rosbag::View images(bag, rosbag::TopicQuery(ssosil_demo_bag::IMAGE_TOPIC));
    rosbag::View actions(bag, rosbag::TopicQuery(ssosil_demo_bag::ACTION_TOPIC));
    rosbag::View infos(bag, rosbag::TopicQuery(ssosil_demo_bag::EPISODE_INFO_TOPIC));
    ASSERT_EQ(infos.size(), 1u) << name;
    const auto info = infos.begin()->instantiate<ssosil_msgs::EpisodeInfo>();
    ASSERT_TRUE(info) << name;
    EXPECT_EQ(info->env, env_name_);
    EXPECT_EQ(images.size(), info->steps + 1) << name;
    EXPECT_EQ(actions.size(), info->steps) << name;
    EXPECT_EQ(info->image_width, image_size_);
    // The success rule the episode ran under (config/sim.yaml defaults).
    EXPECT_EQ(info->max_steps, env_ == "pinpad" ? 60u : 50u);
    EXPECT_EQ(info->success_hold_steps, env_ == "pinpad" ? 0u : 10u);
    if (env_ != "pinpad") EXPECT_LT(info->steps, info->max_steps) << "ends on success";
    EXPECT_NE(name.find("task0" + std::to_string(info->task_id)), std::string::npos) << name;
    if (env_ == "scene") EXPECT_EQ(info->task_name.rfind("reach_", 0), 0u) << info->task_name;
    successes += info->success ? 1 : 0;
    for (const rosbag::MessageInstance& m : images) {
      const auto image = m.instantiate<sensor_msgs::Image>();
      ASSERT_TRUE(image);
      EXPECT_EQ(image->encoding, "rgb8");
      EXPECT_EQ(image->data.size(), image_size_ * image_size_ * 3u);
    }
    for (const rosbag::MessageInstance& m : actions) {
      const auto action = m.instantiate<ssosil_msgs::Action>();
      ASSERT_TRUE(action);
      if (env_ == "pinpad") {
        EXPECT_EQ(action->type, ssosil_msgs::Action::TYPE_DISCRETE);
        EXPECT_TRUE(action->discrete >= 0 && action->discrete < 5);
      } else {
        EXPECT_EQ(action->type, ssosil_msgs::Action::TYPE_CONTINUOUS);
        ASSERT_EQ(action->continuous.size(), 2u);
        for (float v : action->continuous) EXPECT_TRUE(v >= -1.f && v <= 1.f);
      }
    }
  }
  EXPECT_EQ(successes, expected_);  // the expert solves every one of these episodes
}

TEST_F(CollectTest, DemosRecordTheCleanExpertActions) {
  // With DART noise the sim executes perturbed actions; the bags hold the clean ones.
  if (env_ != "pointmass") GTEST_SKIP() << "compares continuous actions";
  std::lock_guard<std::mutex> lock(action_log.mutex);
  const auto clean_of = action_log.bySeedAndStep(action_log.expert);
  const auto applied_of = action_log.bySeedAndStep(action_log.applied);
  int compared = 0, differ = 0;
  for (const std::string& name : bagsIn(out_dir_)) {
    rosbag::Bag bag(out_dir_ + "/" + name, rosbag::bagmode::Read);
    rosbag::View infos(bag, rosbag::TopicQuery(ssosil_demo_bag::EPISODE_INFO_TOPIC));
    ASSERT_EQ(infos.size(), 1u) << name;
    const std::uint32_t seed = infos.begin()->instantiate<ssosil_msgs::EpisodeInfo>()->seed;
    for (const rosbag::MessageInstance& m :
         rosbag::View(bag, rosbag::TopicQuery(ssosil_demo_bag::ACTION_TOPIC))) {
      const auto action = m.instantiate<ssosil_msgs::Action>();
      ASSERT_TRUE(action);
      const ActionLog::Key key{seed, action->observation_seq};
      const auto clean = clean_of.find(key);
      const auto applied = applied_of.find(key);
      if (clean == clean_of.end() || applied == applied_of.end()) continue;
      ++compared;
      EXPECT_EQ(action->continuous, clean->second)
          << name << " at step " << action->observation_seq;
      differ += applied->second != clean->second ? 1 : 0;
    }
  }
  ASSERT_GT(compared, 20) << "too few steps seen on the sim's topics";
  if (dart_noise_ > 0)
    EXPECT_GE(differ, 0.9 * compared) << "executed actions should carry the DART noise";
  else
    EXPECT_EQ(differ, 0) << "without noise the executed action is the expert's";
}

TEST_F(CollectTest, RosbagInfoReadsEveryBag) {
  for (const std::string& name : bagsIn(out_dir_)) {
    const std::string cmd = "rosbag info -y -k compression " + out_dir_ + "/" + name + " 2>&1";
    const ssosil_testing::CommandRun run = ssosil_testing::runCommand(cmd);
    EXPECT_EQ(run.exitCode(), 0) << run.output;
    EXPECT_NE(run.output.find("lz4"), std::string::npos) << name << ": " << run.output;
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_collect");
  ros::NodeHandle nh;
  const ros::Subscriber applied =
      nh.subscribe("sim/action_applied", 1000, &ActionLog::onApplied, &action_log);
  const ros::Subscriber expert =
      nh.subscribe("sim/expert_action", 1000, &ActionLog::onExpert, &action_log);
  const ros::Subscriber status =
      nh.subscribe("sim/status", 1000, &ActionLog::onStatus, &action_log);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
