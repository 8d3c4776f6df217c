// System test of collect.launch: the expert drives the sim, the recorder writes one
// complete, readable, lz4-compressed bag per episode plus index.csv.
#include <dirent.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>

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

class CollectTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    ASSERT_TRUE(pnh.getParam("out_dir", out_dir_));
    ASSERT_TRUE(pnh.getParam("expected_bags", expected_));
    ASSERT_TRUE(pnh.getParam("env", env_));
    image_size_ = env_ == "pinpad" ? 16u : 64u;
    // Collection runs on its own; wait (bounded) until the index lists every episode.
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(90.0);
    while (ros::WallTime::now() < deadline && lineCount(out_dir_ + "/index.csv") < expected_ + 1)
      ros::WallDuration(0.2).sleep();
  }
  std::string out_dir_;
  std::string env_;
  unsigned image_size_ = 0;
  int expected_ = 0;
};

TEST_F(CollectTest, WritesOneCompleteBagPerEpisode) {
  const std::vector<std::string> bags = bagsIn(out_dir_);
  ASSERT_EQ(static_cast<int>(bags.size()), expected_);
  EXPECT_EQ(lineCount(out_dir_ + "/index.csv"), expected_ + 1);
  for (const auto& n : listDir(out_dir_)) EXPECT_FALSE(endsWith(n, ".active")) << n;

  int successes = 0;
  for (const std::string& name : bags) {
    rosbag::Bag bag(out_dir_ + "/" + name, rosbag::bagmode::Read);
    rosbag::View images(bag, rosbag::TopicQuery("/image"));
    rosbag::View actions(bag, rosbag::TopicQuery("/action"));
    rosbag::View infos(bag, rosbag::TopicQuery("/episode_info"));
    ASSERT_EQ(infos.size(), 1u) << name;
    const auto info = infos.begin()->instantiate<ssosil_msgs::EpisodeInfo>();
    ASSERT_TRUE(info) << name;
    EXPECT_EQ(info->env, env_);
    EXPECT_EQ(images.size(), info->steps + 1) << name;
    EXPECT_EQ(actions.size(), info->steps) << name;
    EXPECT_EQ(info->image_width, image_size_);
    EXPECT_NE(name.find("task0" + std::to_string(info->task_id)), std::string::npos) << name;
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

TEST_F(CollectTest, RosbagInfoReadsEveryBag) {
  for (const std::string& name : bagsIn(out_dir_)) {
    const std::string cmd = "rosbag info -y -k compression " + out_dir_ + "/" + name + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    char buf[256];
    std::string out;
    while (fgets(buf, sizeof(buf), p)) out += buf;
    EXPECT_EQ(pclose(p), 0) << out;
    EXPECT_NE(out.find("lz4"), std::string::npos) << name << ": " << out;
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_collect");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
