// System test of the robot walk-through (robot.test): Twist demos recorded with stock
// rosbag record train a tiny model, which conditions the policy node and drives the sim
// standing in for the robot through the same Twist topic; stop sends a zero command.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/LoadCheckpoint.h>
#include <ssosil_msgs/PolicyStatus.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/SetDemo.h>
#include <ssosil_testing/node_test.h>
#include <std_srvs/Trigger.h>

#include "system_test_files.h"

namespace {

using ssosil_test::tail;
using ssosil_testing::MessageLog;
using ssosil_testing::WAIT_S;
using ssosil_testing::waitUntil;

int run(const std::string& command, const std::string& log) {
  const std::string full = "timeout 150 " + command + " >" + log + " 2>&1";
  const int status = std::system(full.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

template <class Srv>
bool call(const std::string& name, Srv& srv) {
  ros::NodeHandle nh;
  ros::ServiceClient c = nh.serviceClient<Srv>(name);
  return c.waitForExistence(ros::Duration(WAIT_S)) && c.call(srv);
}

bool isZero(const geometry_msgs::Twist& t) {
  return t.linear.x == 0 && t.linear.y == 0 && t.linear.z == 0 && t.angular.x == 0 &&
         t.angular.y == 0 && t.angular.z == 0;
}

TEST(RobotWalkThrough, TwistDemosTrainAPolicyThatDrivesTheStandIn) {
  ros::NodeHandle pnh("~");
  std::string work, robot, config;
  ASSERT_TRUE(pnh.getParam("work_dir", work));
  ASSERT_TRUE(pnh.getParam("robot", robot));
  ASSERT_TRUE(pnh.getParam("config", config));
  std::filesystem::create_directories(work);
  const std::string demos = work + "/demos";

  // 1. Demos of the teleoperator (the expert), one stock rosbag record each.
  ASSERT_EQ(run("rosrun ssosil robot_standin.py record --out " + demos +
                    " --tasks 0,1 --per-task 2 --seed 0",
                work + "/record.log"),
            0)
      << tail(work + "/record.log");
  const std::vector<std::string> bags = {"task00_seed0.bag", "task00_seed1.bag", "task01_seed2.bag",
                                         "task01_seed3.bag"};
  for (const std::string& b : bags)
    ASSERT_TRUE(std::filesystem::exists(demos + "/" + b)) << b << "\n"
                                                          << tail(work + "/record.log");

  // 2. The split and a tiny model, both reading the Twist commands by the robot file.
  const std::string labels = demos + "/labels.yaml";
  ASSERT_EQ(run("rosrun ssosil_learning make_split --dataset " + demos + " --robot " + robot +
                    " --fraction 1 --validation 0 --held-out 2,3,4,5,6,7,8,9 --out " + labels,
                work + "/split.log"),
            0)
      << tail(work + "/split.log");
  ASSERT_EQ(run("rosrun ssosil_learning train --config " + config + " --dataset " + demos +
                    " --labels " + labels + " --run-dir " + work + "/run --set robot_file=" + robot,
                work + "/train.log"),
            0)
      << tail(work + "/train.log");
  // Without the robot file the same bags are no training data (no ssosil_msgs/Action).
  EXPECT_NE(run("rosrun ssosil_learning dataset_summary " + demos, work + "/no_robot.log"), 0);
  EXPECT_NE(ssosil_test::readFile(work + "/no_robot.log").find("no ssosil_msgs/Action topic"),
            std::string::npos)
      << tail(work + "/no_robot.log");

  // 3. The teleoperator goes; the policy takes over the same /cmd_vel.
  ASSERT_EQ(run("rosnode kill /sim/expert_node", work + "/kill.log"), 0)
      << tail(work + "/kill.log");
  ssosil_msgs::LoadCheckpoint load;
  load.request.checkpoint = work + "/run";
  ASSERT_TRUE(call("/policy/load_checkpoint", load));
  ASSERT_TRUE(load.response.success) << load.response.message;
  ssosil_msgs::SetDemo demo;
  demo.request.bag_path = demos + "/task00_seed0.bag";
  ASSERT_TRUE(call("/policy/set_demo", demo));
  ASSERT_TRUE(demo.response.success) << demo.response.message;

  ros::NodeHandle nh;
  MessageLog<geometry_msgs::Twist> commands;
  commands.subscribe(nh, "/cmd_vel");
  MessageLog<ssosil_msgs::EpisodeStatus> status;
  status.subscribe(nh, "/sim/status");
  MessageLog<ssosil_msgs::Action> applied;
  applied.subscribe(nh, "/sim/action_applied");
  // The policy and the teleoperator's adapter (silent now that the expert is gone).
  ASSERT_TRUE(waitUntil([&] {
    return commands.subscriber().getNumPublishers() >= 2 &&
           applied.subscriber().getNumPublishers() > 0;
  }));

  ssosil_msgs::Reset reset;
  reset.request.task_id = 0;
  reset.request.seed = 100;
  ASSERT_TRUE(call("/sim/reset", reset));
  ASSERT_TRUE(reset.response.success) << reset.response.message;
  const std::uint64_t episode = reset.response.episode;
  std_srvs::Trigger start;
  ASSERT_TRUE(call("/policy/start", start));
  ASSERT_TRUE(start.response.success) << start.response.message;

  // The policy's Twist commands move the stand-in: the sim applies them as actions.
  const std::size_t applied_before = applied.size();
  ASSERT_TRUE(status.waitFor(
      [&](const ssosil_msgs::EpisodeStatus& s) {
        return s.episode == episode && (s.step >= 10 || s.done);
      },
      WAIT_S))
      << "the stand-in did not step under the policy";
  std_srvs::Trigger stop;
  ASSERT_TRUE(call("/policy/stop", stop));
  ASSERT_TRUE(stop.response.success) << stop.response.message;
  ASSERT_TRUE(commands.waitFor([](const geometry_msgs::Twist& t) { return !isZero(t); }))
      << "the policy sent only zero commands";
  const auto zero = commands.waitLatest(isZero);
  ASSERT_TRUE(zero) << "no zero command on stop";

  // Every applied action is a policy command read back through the robot file (scale 0.5).
  const std::vector<geometry_msgs::Twist> sent = commands.all();
  const std::vector<ssosil_msgs::Action> got = applied.all();
  int matched = 0;
  for (std::size_t i = applied_before; i < got.size(); ++i) {
    if (got[i].continuous.size() != 2u) continue;
    for (const geometry_msgs::Twist& t : sent)
      if (std::abs(got[i].continuous[0] - t.linear.x / 0.5) < 1e-5 &&
          std::abs(got[i].continuous[1] - t.linear.y / 0.5) < 1e-5) {
        ++matched;
        break;
      }
  }
  EXPECT_GE(matched, 5) << "of " << got.size() - applied_before << " applied actions";
}

}  // namespace

int main(int argc, char** argv) { return ssosil_testing::runNodeTests(argc, argv, "test_robot"); }
