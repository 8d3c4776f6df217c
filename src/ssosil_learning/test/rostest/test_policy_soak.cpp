// policy_node in camera mode under a long run: a camera at 100 Hz throughout, and 1000
// rounds of set_demo (alternating between two demos; demos change between episodes), start,
// a command, stop. Every call must condition the node (the status' count grows by one each
// time, the embedding follows the demo), every round must drive, and the node's resident
// memory after the rounds must stay within a bound of what it was after a warm-up: a leak of
// one demo's frames per call would exceed it many times.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <sensor_msgs/Image.h>
#include <std_srvs/Trigger.h>

#include "bag_fixtures.h"
#include "policy_test_support.h"
#include "ssosil_learning/data/robot_config.h"
#include "tiny_checkpoint.h"

namespace ssosil_learning {
namespace {

namespace fs = std::filesystem;
using test::PolicyClient;
using test::waitUntil;

constexpr int WARM_UP_CALLS = 50;
constexpr int CALLS = 1000;
constexpr double CAMERA_HZ = 100.0;
constexpr long RSS_GROWTH_LIMIT_KB = 16 * 1024;
// ThreadSanitizer keeps shadow and history memory for what the node allocates (+148 MB over
// the 1000 rounds in its run of the suite): the bound is checked in the plain and the
// AddressSanitizer builds, where the node is built as this test is.
#if defined(__SANITIZE_THREAD__)
constexpr bool RSS_IS_THE_NODES = false;
#else
constexpr bool RSS_IS_THE_NODES = true;
#endif

// A field of /proc/<pid>/status in kB ("VmRSS", "VmHWM"); -1 if unreadable.
long procStatusKb(int pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

sensor_msgs::Image frame(int k) {
  sensor_msgs::Image img;
  img.header.stamp = ros::Time::now();
  img.header.frame_id = "camera";
  img.width = img.height = 32;
  img.encoding = "rgb8";
  img.step = 96;
  img.data.resize(96 * 32);
  for (std::size_t i = 0; i < img.data.size(); ++i)
    img.data[i] = static_cast<std::uint8_t>((i * 7 + static_cast<std::size_t>(k) * 31) % 251);
  return img;
}

TEST(PolicySoak, CameraAt100HzAnd1000SetDemoRoundsKeepMemoryFlat) {
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::string samples, robot_file;
  ASSERT_TRUE(pnh.getParam("sample_bags", samples));
  ASSERT_TRUE(pnh.getParam("robot", robot_file));
  const RobotConfig robot = loadRobotConfig(robot_file);
  test::TempDir tmp;
  const std::string run = test::trainTinyCheckpoint("pointmass", samples, tmp.path());
  std::vector<std::string> demos;
  for (const auto& e : fs::directory_iterator(samples + "/pointmass"))
    if (e.path().extension() == ".bag") demos.push_back(e.path().string());
  std::sort(demos.begin(), demos.end());
  ASSERT_GE(demos.size(), 2u);
  demos.resize(2);

  PolicyClient policy("/soak");
  ASSERT_TRUE(policy.connect());
  const int pid = ssosil_testing::pidOf("/soak/policy_node");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(policy.load(run).success);
  const auto first = policy.setDemo(demos[0]);
  ASSERT_TRUE(first.success) << first.message;

  test::MessageLog<geometry_msgs::Twist> commands;
  commands.subscribe(nh, robot.command.topic);
  ros::Publisher camera = nh.advertise<sensor_msgs::Image>(robot.image_topic, 10);
  ASSERT_TRUE(waitUntil([&] {
    return camera.getNumSubscribers() > 0 && commands.subscriber().getNumPublishers() > 0;
  }));
  struct Camera {
    std::atomic<bool> streaming{true};
    std::thread thread;
    ~Camera() {
      streaming = false;
      if (thread.joinable()) thread.join();
    }
  } cam;
  cam.thread = std::thread([&] {
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / CAMERA_HZ));
    auto next = std::chrono::steady_clock::now();
    for (int k = 0; cam.streaming && ros::ok(); ++k) {
      camera.publish(frame(k));
      next += period;
      std::this_thread::sleep_until(next);
    }
  });
  ros::ServiceClient start = nh.serviceClient<std_srvs::Trigger>("/soak/policy/start");
  ros::ServiceClient stop = nh.serviceClient<std_srvs::Trigger>("/soak/policy/stop");
  auto trigger = [](ros::ServiceClient& c) {
    std_srvs::Trigger t;
    return c.call(t) && t.response.success;
  };

  // One round: set the demo, drive until a command comes, stop.
  const std::uint32_t base = policy.waitConditionings(1)->conditionings;
  auto round = [&](int i) {
    const auto r = policy.setDemo(demos[i % 2]);
    if (!r.success) return ::testing::AssertionFailure() << "round " << i << ": " << r.message;
    const std::size_t before = commands.size();
    if (!trigger(start)) return ::testing::AssertionFailure() << "round " << i << ": start";
    if (!commands.waitForNext(before))
      return ::testing::AssertionFailure() << "round " << i << ": no command";
    if (!trigger(stop)) return ::testing::AssertionFailure() << "round " << i << ": stop";
    return ::testing::AssertionSuccess();
  };
  for (int i = 0; i < WARM_UP_CALLS; ++i) ASSERT_TRUE(round(i));
  ASSERT_TRUE(policy.waitConditionings(base + WARM_UP_CALLS));
  const long rss_before = procStatusKb(pid, "VmRSS");
  const std::size_t commands_before = commands.size();
  // The embedding of each demo is fixed: the last one must be that of the last demo set.
  std::vector<std::vector<float>> embedding(2);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < CALLS; ++i) {
    ASSERT_TRUE(round(i));
    if (i < 2) {
      const auto s = policy.waitConditionings(base + WARM_UP_CALLS + i + 1);
      ASSERT_TRUE(s);
      embedding[i % 2] = s->embedding;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto last = policy.waitConditionings(base + WARM_UP_CALLS + CALLS);
  ASSERT_TRUE(last) << "not every set_demo call conditioned the node";
  EXPECT_EQ(last->conditionings, base + WARM_UP_CALLS + CALLS);
  EXPECT_EQ(last->embedding, embedding[(CALLS - 1) % 2]) << "the last demo is not the one set";
  EXPECT_NE(embedding[0], embedding[1]) << "precondition: the two demos differ";
  const long rss_after = procStatusKb(pid, "VmRSS");
  const long hwm = procStatusKb(pid, "VmHWM");
  const std::size_t commands_during = commands.size() - commands_before;

  std::printf(
      "policy soak: %d rounds of set_demo, start, stop in %.1f s with a %.0f Hz camera; %zu "
      "commands, %u frames "
      "(%u replaced before acted on); RSS %ld kB -> %ld kB (%+ld kB, %.1f kB per call), peak "
      "%ld kB\n",
      CALLS, seconds, CAMERA_HZ, commands_during, last->frames, last->frames_dropped, rss_before,
      rss_after, rss_after - rss_before, static_cast<double>(rss_after - rss_before) / CALLS, hwm);
  ::testing::Test::RecordProperty("rss_before_kb", std::to_string(rss_before));
  ::testing::Test::RecordProperty("rss_after_kb", std::to_string(rss_after));
  ::testing::Test::RecordProperty("rounds_seconds", std::to_string(seconds));
  ASSERT_GT(rss_before, 0);
  if (RSS_IS_THE_NODES) {
    EXPECT_LT(rss_after - rss_before, RSS_GROWTH_LIMIT_KB);
  }
  // Every round waited for a command computed from the camera; how many of the 100 Hz
  // frames the node received depends on the machine's speed (printed above), so it is no
  // assertion.
  ::testing::Test::RecordProperty("frames", std::to_string(last->frames));
}

}  // namespace
}  // namespace ssosil_learning

int main(int argc, char** argv) {
  return ssosil_learning::test::runNodeTests(argc, argv, "test_policy_soak");
}
