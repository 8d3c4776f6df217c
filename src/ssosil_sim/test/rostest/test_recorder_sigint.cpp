// Node test of recorder_node (run by recorder_sigint.test): the gtest starts recorder_node in
// /sim as a child process, drives one complete pointmass episode and the start of a second
// one through sim_node, then stops the recorder with SIGINT. The first episode must be one
// complete bag; the second must leave nothing behind. Then the same with SIGKILL, after
// which the next recorder cleans up.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ssosil_demo_bag/format.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/RecorderReady.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_testing/node_test.h>

namespace ssosil_sim {
namespace {

namespace fs = std::filesystem;

using ssosil_testing::MessageLog;
using ssosil_testing::WAIT_S;
using ssosil_testing::waitUntil;

constexpr std::uint32_t EPISODE_STEPS = 50;
constexpr std::uint32_t PARTIAL_STEPS = 10;

std::size_t countMessages(const rosbag::Bag& bag, const std::string& topic) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  return view.size();
}

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  return names;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

class RecorderSigintTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char dir[] = "/tmp/ssosil_test_recorder_sigint_XXXXXX";
    ASSERT_NE(::mkdtemp(dir), nullptr);
    out_dir_ = dir;
    ros::NodeHandle sim("/sim");
    status_.subscribe(sim, "status");
    ready_.subscribe(sim, "recorder_ready");
    recorded_.subscribe(sim, "episode_recorded");
    action_pub_ = sim.advertise<ssosil_msgs::Action>("action", 100);
    reset_client_ = sim.serviceClient<ssosil_msgs::Reset>("reset");
    ASSERT_TRUE(ros::service::waitForService(sim.resolveName("reset"), ros::Duration(WAIT_S)))
        << "sim_node in /sim is not up";
    ASSERT_TRUE(waitUntil([this] {
      return action_pub_.getNumSubscribers() > 0 && status_.subscriber().getNumPublishers() > 0;
    }));
  }

  void TearDown() override {
    if (recorder_pid_ > 0) {  // still running after a failure: make sure it goes
      ::kill(recorder_pid_, SIGKILL);
      ::waitpid(recorder_pid_, nullptr, 0);
    }
    if (HasFailure()) {
      std::cerr << "recorder output kept in " << out_dir_ << "\n";
    } else {
      std::error_code ec;
      fs::remove_all(out_dir_, ec);
    }
  }

  // fork/exec of `rosrun ssosil_sim recorder_node` in /sim (rosrun execs the node, so the
  // child's pid is the recorder's).
  void startRecorder() {
    std::vector<std::string> args = {"rosrun",           "ssosil_sim", "recorder_node",
                                     "__name:=recorder", "__ns:=/sim", "_out_dir:=" + out_dir_};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0) << "fork failed";
    if (pid == 0) {
      ::execvp(argv[0], argv.data());
      ::_exit(127);
    }
    recorder_pid_ = pid;
  }

  // Waits (bounded) for the recorder to exit; returns its wait status, nullopt on timeout.
  std::optional<int> waitRecorderExit(double timeout_s) {
    std::optional<int> result;
    waitUntil(
        [&] {
          int status = 0;
          if (::waitpid(recorder_pid_, &status, WNOHANG) == recorder_pid_) {
            result = status;
            recorder_pid_ = -1;
          }
          return result.has_value();
        },
        timeout_s);
    return result;
  }

  std::optional<ssosil_msgs::EpisodeStatus> reset(int task_id, std::uint32_t seed) {
    ssosil_msgs::Reset srv;
    srv.request.task_id = task_id;
    srv.request.seed = seed;
    if (!reset_client_.call(srv) || !srv.response.success) {
      ADD_FAILURE() << "reset failed: " << srv.response.message;
      return std::nullopt;
    }
    return status_.waitFor(0, [&](const ssosil_msgs::EpisodeStatus& s) {
      return s.episode == srv.response.episode && s.step == 0;
    });
  }

  // Publishes zero actions with the right sequence until `steps` steps were taken.
  bool step(ssosil_msgs::EpisodeStatus status, std::uint32_t steps) {
    for (std::uint32_t k = 0; k < steps; ++k) {
      ssosil_msgs::Action action;
      action.header.stamp = status.header.stamp;
      action.observation_seq = status.step;
      action.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
      action.continuous = {0.f, 0.f};
      const std::size_t n = status_.size();
      action_pub_.publish(action);
      const std::uint32_t next_step = status.step + 1;
      const auto next = status_.waitFor(n, [&](const ssosil_msgs::EpisodeStatus& s) {
        return s.episode == status.episode && s.step == next_step;
      });
      if (!next) {
        ADD_FAILURE() << "no status for step " << next_step;
        return false;
      }
      status = *next;
    }
    return true;
  }

  // Starts the recorder, records episode 1 (task 0, seed 1) whole and the first steps of
  // episode 2 (task 1, seed 2), until the recorder holds episode 2's partial bag. Returns
  // episode 1's announced info; nullopt (with a failure) when a step did not happen.
  std::optional<ssosil_msgs::EpisodeInfo> recordOneAndStartAnother() {
    startRecorder();
    if (!ready_.waitFor(0, [](const ssosil_msgs::RecorderReady&) { return true; })) {
      ADD_FAILURE() << "recorder_ready never came";
      return std::nullopt;
    }
    if (!waitUntil([this] { return recorded_.subscriber().getNumPublishers() > 0; }))
      return std::nullopt;
    auto s = reset(0, 1);
    if (!s || !step(*s, EPISODE_STEPS)) return std::nullopt;
    const auto info = recorded_.waitFor(0, [](const ssosil_msgs::EpisodeInfo&) { return true; });
    if (!info) return std::nullopt;
    s = reset(1, 2);
    if (!s || !step(*s, PARTIAL_STEPS)) return std::nullopt;
    const std::string active = out_dir_ + "/pointmass_task01_seed000002.bag.active";
    if (!waitUntil([&] { return fs::exists(active); })) {
      ADD_FAILURE() << "the recorder never opened " << active;
      return std::nullopt;
    }
    return info;
  }

  std::string out_dir_;
  pid_t recorder_pid_ = -1;
  MessageLog<ssosil_msgs::EpisodeStatus> status_;
  MessageLog<ssosil_msgs::RecorderReady> ready_;
  MessageLog<ssosil_msgs::EpisodeInfo> recorded_;
  ros::Publisher action_pub_;
  ros::ServiceClient reset_client_;
};

TEST_F(RecorderSigintTest, CompleteEpisodeKeptPartialEpisodeRemoved) {
  const auto info = recordOneAndStartAnother();
  ASSERT_TRUE(info) << "episode_recorded never came";
  EXPECT_EQ(info->env, "pointmass");
  EXPECT_EQ(info->task_id, 0);
  EXPECT_EQ(info->seed, 1u);
  EXPECT_EQ(info->steps, EPISODE_STEPS);
  const std::string partial_base = "pointmass_task01_seed000002";

  ASSERT_EQ(::kill(recorder_pid_, SIGINT), 0);
  const auto exit_status = waitRecorderExit(WAIT_S);
  ASSERT_TRUE(exit_status) << "recorder_node did not exit after SIGINT";
  ASSERT_TRUE(WIFEXITED(*exit_status)) << "recorder_node died from a signal";
  EXPECT_EQ(WEXITSTATUS(*exit_status), 0);

  // Nothing of episode 2 and no temporary file is left.
  for (const std::string& name : listDir(out_dir_)) {
    EXPECT_FALSE(endsWith(name, ".active")) << name;
    EXPECT_NE(name.rfind(partial_base, 0), 0u)
        << "left over from the interrupted episode: " << name;
  }

  // The bag of episode 1 is complete.
  const std::string bag_path = out_dir_ + "/pointmass_task00_seed000001.bag";
  ASSERT_TRUE(fs::exists(bag_path));
  rosbag::Bag bag;
  ASSERT_NO_THROW(bag.open(bag_path, rosbag::bagmode::Read));
  EXPECT_EQ(countMessages(bag, ssosil_demo_bag::IMAGE_TOPIC), EPISODE_STEPS + 1);
  EXPECT_EQ(countMessages(bag, ssosil_demo_bag::ACTION_TOPIC), EPISODE_STEPS);
  rosbag::View info_view(bag, rosbag::TopicQuery(ssosil_demo_bag::EPISODE_INFO_TOPIC));
  ASSERT_EQ(info_view.size(), 1u);
  const auto bag_info = info_view.begin()->instantiate<ssosil_msgs::EpisodeInfo>();
  ASSERT_TRUE(bag_info);
  EXPECT_EQ(bag_info->env, "pointmass");
  EXPECT_EQ(bag_info->task_id, 0);
  EXPECT_EQ(bag_info->seed, 1u);
  EXPECT_EQ(bag_info->steps, EPISODE_STEPS);
  EXPECT_EQ(bag_info->image_width, 64u);
  EXPECT_EQ(bag_info->image_height, 64u);
  bag.close();

  // index.csv: the header and exactly one data line, for episode 1.
  std::ifstream index(out_dir_ + "/index.csv");
  ASSERT_TRUE(index.good()) << "no index.csv";
  std::string header;
  ASSERT_TRUE(std::getline(index, header));
  EXPECT_EQ(header.rfind("file,", 0), 0u) << header;
  std::vector<std::string> lines;
  for (std::string line; std::getline(index, line);)
    if (!line.empty()) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("pointmass_task00_seed000001.bag,", 0), 0u) << lines[0];
}

// SIGKILL leaves no chance to clean up: the partial bag stays under its `.active` name, and
// the next recorder started on the directory removes it and lists the complete bag as
// recorded, so a relaunched collection skips that episode.
TEST_F(RecorderSigintTest, KilledRecorderPartialBagRemovedByTheNext) {
  ASSERT_TRUE(recordOneAndStartAnother());
  const std::string partial_active = out_dir_ + "/pointmass_task01_seed000002.bag.active";

  ASSERT_EQ(::kill(recorder_pid_, SIGKILL), 0);
  const auto exit_status = waitRecorderExit(WAIT_S);
  ASSERT_TRUE(exit_status && WIFSIGNALED(*exit_status));
  ASSERT_TRUE(fs::exists(partial_active)) << "precondition: SIGKILL leaves the partial bag";

  const std::size_t readies = ready_.size();
  ASSERT_NO_FATAL_FAILURE(startRecorder());
  const auto ready =
      ready_.waitFor(readies, [](const ssosil_msgs::RecorderReady&) { return true; });
  ASSERT_TRUE(ready) << "the second recorder never became ready";
  EXPECT_FALSE(fs::exists(partial_active));
  EXPECT_EQ(ready->out_dir, out_dir_);
  ASSERT_EQ(ready->recorded.size(), 1u);
  EXPECT_EQ(ready->recorded[0].env, "pointmass");
  EXPECT_EQ(ready->recorded[0].task_id, 0);
  EXPECT_EQ(ready->recorded[0].seed, 1u);
  std::vector<std::string> names = listDir(out_dir_);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"index.csv", "pointmass_task00_seed000001.bag"}));
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  return ssosil_testing::runNodeTests(argc, argv, "test_recorder_sigint");
}
