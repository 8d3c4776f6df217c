// Node test of teleop_node (run by teleop_pointmass.test and teleop_pinpad.test): teleop_node
// with key_source topic drives sim_node in lockstep from scripted keys on /teleop/keys while
// recorder_node records. The agent must move where the keys say, and the recorder must write
// one valid demo bag holding exactly the actions the keys asked for. Then two teleop nodes
// with a bad ~task or the wrong ~env must end with exit status 1 and say why.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <ssosil_demo_bag/episode_digest.h>
#include <ssosil_demo_bag/format.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/SimState.h>
#include <ssosil_testing/node_test.h>
#include <std_msgs/String.h>

#include "ssosil_sim/env_config.h"
#include "ssosil_sim/pin_pad_env.h"
#include "ssosil_sim/pin_pad_layout.h"

namespace ssosil_sim {
namespace {

namespace fs = std::filesystem;

using ssosil_testing::CommandRun;
using ssosil_testing::MessageLog;
using ssosil_testing::runCommand;
using ssosil_testing::WAIT_S;
using ssosil_testing::waitUntil;

// Runs `rosrun ssosil_sim teleop_node <args>` under this test's master, bounded by timeout.
CommandRun runTeleop(const std::string& args) {
  const std::string command =
      "timeout -k 5 40 rosrun ssosil_sim teleop_node " + args + " </dev/null 2>&1";
  return runCommand(command);
}

class TeleopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle pnh("~");
    ASSERT_TRUE(pnh.getParam("env", env_));
    pnh.param("scene", scene_, scene_);
    pnh.param("env_name", env_name_, env_);
    ASSERT_TRUE(pnh.getParam("out_dir", out_dir_));
    ASSERT_TRUE(pnh.getParam("task", task_));
    ASSERT_TRUE(pnh.getParam("seed", seed_));
    ASSERT_TRUE(pnh.getParam("force", force_));
    ASSERT_TRUE(pnh.getParam("max_steps", max_steps_));
    ros::NodeHandle nh;
    ros::NodeHandle sim("/sim");
    status_.subscribe(sim, "status");
    states_.subscribe(sim, "state");
    recorded_.subscribe(sim, "episode_recorded");
    keys_pub_ = nh.advertise<std_msgs::String>("/teleop/keys", 10);
  }

  void TearDown() override {
    if (HasFailure()) {
      std::cerr << "recorder output kept in " << out_dir_ << "\n";
    } else {
      std::error_code ec;
      fs::remove_all(out_dir_, ec);
    }
  }

  void sendKeys(const std::string& text) {
    std_msgs::String msg;
    msg.data = text;
    keys_pub_.publish(msg);
  }

  // The one bag of the episode: its episode info, images and actions, in bag order, and
  // the digest recomputed from them.
  struct Bag {
    ssosil_msgs::EpisodeInfo info;
    std::size_t infos = 0;
    std::vector<sensor_msgs::Image> images;
    std::vector<ssosil_msgs::Action> actions;
    std::string digest;
  };
  Bag readBag(const std::string& path) {
    Bag out;
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    ssosil_demo_bag::EpisodeDigest digest;
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{
                               ssosil_demo_bag::IMAGE_TOPIC, ssosil_demo_bag::ACTION_TOPIC}));
    for (const rosbag::MessageInstance& m : view) {
      if (auto im = m.instantiate<sensor_msgs::Image>()) {
        digest.addImage(m.getTime().toNSec(), im->width, im->height, im->data.data(),
                        im->data.size());
        out.images.push_back(*im);
      }
      if (auto a = m.instantiate<ssosil_msgs::Action>()) {
        digest.addAction(m.getTime().toNSec(), *a);
        out.actions.push_back(*a);
      }
    }
    out.digest = digest.text();
    for (const rosbag::MessageInstance& m :
         rosbag::View(bag, rosbag::TopicQuery(ssosil_demo_bag::EPISODE_INFO_TOPIC)))
      if (auto info = m.instantiate<ssosil_msgs::EpisodeInfo>()) {
        out.info = *info;
        ++out.infos;
      }
    return out;
  }

  std::string env_, out_dir_;
  std::string scene_;     // env scene: the task file
  std::string env_name_;  // what the sim runs: env_, or the scene file's name
  int task_ = 0, seed_ = 0, max_steps_ = 0;
  double force_ = 0.0;
  MessageLog<ssosil_msgs::EpisodeStatus> status_;
  MessageLog<ssosil_msgs::SimState> states_;
  MessageLog<ssosil_msgs::EpisodeInfo> recorded_;
  ros::Publisher keys_pub_;
};

TEST_F(TeleopTest, KeysDriveTheSimAndTheRecorderWritesTheDemo) {
  // teleop_node starts episode 1 (~task, ~seed) once the recorder is ready.
  const auto start = states_.waitFor([](const ssosil_msgs::SimState& s) { return s.step == 0; });
  ASSERT_TRUE(start) << "no step-0 state: teleop_node did not start an episode";
  EXPECT_EQ(start->env, env_name_);
  EXPECT_EQ(start->task_id, task_);
  EXPECT_EQ(start->seed, static_cast<std::uint32_t>(seed_));
  const std::uint64_t episode = start->episode;
  ASSERT_TRUE(waitUntil([&] { return keys_pub_.getNumSubscribers() > 0; }))
      << "teleop_node does not listen on /teleop/keys";

  // The keys, chosen toward the middle of the world so that no wall stops the agent.
  std::vector<ssosil_msgs::Action> expected;
  if (env_ == "scene") {
    // The reacher's default keys: right/left on action 0 (the fingertip's x velocity).
    sendKeys("right");
    ssosil_msgs::Action a;
    a.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
    a.continuous = {static_cast<float>(force_), 0.f};
    expected.assign(max_steps_, a);
  } else if (env_ == "pointmass") {
    // Hold one direction (the hold window is longer than the episode).
    const bool right = start->agent_position.x < 0.0;
    sendKeys(right ? "right" : "a");
    ssosil_msgs::Action a;
    a.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
    a.continuous = {static_cast<float>(right ? force_ : -force_), 0.f};
    expected.assign(max_steps_, a);
  } else {
    const int col = static_cast<int>(start->agent_position.x);
    const int row = static_cast<int>(start->agent_position.y);
    const bool right = col < pin_pad::COLS / 2, down = row < pin_pad::ROWS / 2;
    const std::string h = right ? "d" : "left", h2 = right ? "right" : "a";
    const std::string v = down ? "s" : "up";
    // Six presses (the sim's step limit): 4 columns and 1 row toward the middle, one wait.
    sendKeys(h + " " + h2 + " " + h + " " + v + " space " + h2);
    const int hm = right ? pin_pad::RIGHT : pin_pad::LEFT, vm = down ? pin_pad::DOWN : pin_pad::UP;
    for (int move : {hm, hm, hm, vm, static_cast<int>(pin_pad::NOOP), hm}) {
      ssosil_msgs::Action a;
      a.type = ssosil_msgs::Action::TYPE_DISCRETE;
      a.discrete = move;
      expected.push_back(a);
    }
    ASSERT_EQ(static_cast<int>(expected.size()), max_steps_);
  }

  const auto done = status_.waitFor(
      [&](const ssosil_msgs::EpisodeStatus& s) { return s.episode == episode && s.done; });
  ASSERT_TRUE(done) << "the episode did not end";
  const std::uint32_t steps = done->step;
  if (env_ == "pinpad") {
    EXPECT_EQ(steps, static_cast<std::uint32_t>(max_steps_));  // no pad pair on this path
  } else {
    EXPECT_LE(steps, static_cast<std::uint32_t>(max_steps_));
  }
  EXPECT_EQ(done->rejected_actions, 0u) << "teleop_node sent an action the sim refused";

  // The agent moved where the keys said.
  const auto end = states_.waitFor(
      [&](const ssosil_msgs::SimState& s) { return s.episode == episode && s.step == steps; });
  ASSERT_TRUE(end);
  const double dx = end->agent_position.x - start->agent_position.x;
  const double dy = end->agent_position.y - start->agent_position.y;
  if (env_ == "scene") {
    ASSERT_FALSE(start->joint_positions.empty());
    EXPECT_GT(dx, 0.05) << "the fingertip did not go right";
  } else if (env_ == "pointmass") {
    const double sign = expected[0].continuous[0] > 0 ? 1.0 : -1.0;
    EXPECT_GT(sign * dx, 0.2) << "the agent did not go " << (sign > 0 ? "right" : "left");
    EXPECT_LT(std::abs(dy), 0.05) << "no key pushed along y";
  } else {
    const double hs = expected[0].discrete == pin_pad::RIGHT ? 1.0 : -1.0;
    const double vs = expected[3].discrete == pin_pad::DOWN ? 1.0 : -1.0;
    EXPECT_DOUBLE_EQ(dx, 4.0 * hs);
    EXPECT_DOUBLE_EQ(dy, 1.0 * vs);
    // The sim's own environment, stepped with the same moves, ends in the same cell.
    EnvConfig config;
    config.env = "pinpad";
    config.pinpad_max_steps = max_steps_;
    PinPadEnv env(config);
    env.reset(task_, static_cast<std::uint32_t>(seed_));
    for (const auto& a : expected) env.step(Action::makeDiscrete(a.discrete));
    EXPECT_DOUBLE_EQ(env.state().agent_position.x, end->agent_position.x);
    EXPECT_DOUBLE_EQ(env.state().agent_position.y, end->agent_position.y);
  }

  // The demo bag.
  const auto info = recorded_.waitFor([&](const ssosil_msgs::EpisodeInfo& i) {
    return i.task_id == task_ && i.seed == static_cast<std::uint32_t>(seed_);
  });
  ASSERT_TRUE(info) << "the recorder reported no bag";
  char name[128];
  std::snprintf(name, sizeof(name), "%s_task%02d_seed%06d.bag", env_name_.c_str(), task_, seed_);
  const std::string path = out_dir_ + "/" + name;
  ASSERT_TRUE(fs::exists(path)) << path;
  const Bag bag = readBag(path);
  ASSERT_EQ(bag.infos, 1u);
  EXPECT_EQ(bag.info.env, env_name_);
  EXPECT_EQ(bag.info.task_id, task_);
  EXPECT_EQ(bag.info.seed, static_cast<std::uint32_t>(seed_));
  EXPECT_EQ(bag.info.steps, steps);
  EXPECT_EQ(bag.info.source, "teleop");
  EXPECT_EQ(bag.images.size(), bag.actions.size() + 1);
  EXPECT_EQ(bag.actions.size(), steps);
  EXPECT_EQ(bag.info.content_digest, bag.digest);
  EXPECT_EQ(bag.info.content_digest.rfind("xxh3-128:", 0), 0u);
  // Exactly the actions the keys asked for, one per observation, in order.
  ASSERT_LE(bag.actions.size(), expected.size());
  for (std::size_t k = 0; k < bag.actions.size(); ++k) {
    const ssosil_msgs::Action& a = bag.actions[k];
    EXPECT_EQ(a.observation_seq, k);
    EXPECT_EQ(a.header.stamp, bag.images[k].header.stamp) << "action " << k;
    EXPECT_EQ(a.type, expected[k].type) << "action " << k;
    if (a.type == ssosil_msgs::Action::TYPE_DISCRETE) {
      EXPECT_EQ(a.discrete, expected[k].discrete) << "action " << k;
    } else {
      ASSERT_EQ(a.continuous.size(), 2u);
      EXPECT_FLOAT_EQ(a.continuous[0], expected[k].continuous[0]) << "action " << k;
      EXPECT_FLOAT_EQ(a.continuous[1], expected[k].continuous[1]) << "action " << k;
    }
  }
  for (const auto& image : bag.images) EXPECT_EQ(image.encoding, "rgb8");
}

// After the recorded episode; neither changes the sim (a refused reset changes nothing).
TEST_F(TeleopTest, UnknownTaskEndsTheNodeWithTheSimsReason) {
  const CommandRun run = runTeleop("__name:=teleop_bad_task _env:=" + env_ + " _scene:=" + scene_ +
                                   " _key_source:=topic _task:=99");
  ASSERT_TRUE(run.exited()) << run.output;
  EXPECT_EQ(run.exitCode(), 1) << run.output;
  EXPECT_NE(run.output.find("~task 99"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("unknown task"), std::string::npos) << run.output;
}

TEST_F(TeleopTest, WrongEnvEndsTheNode) {
  const std::string other = env_name_ == "pinpad" ? "pointmass" : "pinpad";
  const CommandRun run =
      runTeleop("__name:=teleop_wrong_env _env:=" + other + " _key_source:=topic _task:=1");
  ASSERT_TRUE(run.exited()) << run.output;
  EXPECT_EQ(run.exitCode(), 1) << run.output;
  EXPECT_NE(run.output.find("~env is " + other + " but the sim in /sim runs " + env_name_),
            std::string::npos)
      << run.output;
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) { return ssosil_testing::runNodeTests(argc, argv, "test_teleop"); }
