// own_demo.test: a demo recorded with stock `rosbag record` while a test controller drives
// the sim conditions the policy by path and by `rosbag play` with a remap, with the same z
// as our recorder's bag of the same episode; a played demo of one frame is refused and the
// conditioning kept.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/Reset.h>
#include <std_srvs/Trigger.h>

#include "bag_fixtures.h"
#include "policy_test_support.h"
#include "tiny_checkpoint.h"

namespace fs = std::filesystem;
using namespace ssosil_learning;
using test::contains;
using test::MessageLog;
using test::PolicyClient;
using test::waitUntil;

namespace {

// Starts a command (argv) in its own process group; stop() sends SIGINT to the group (the
// `rosbag` script and the recorder it starts) and waits for the command to exit.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv) {
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execvp(args[0], args.data());
      _exit(127);
    }
  }
  int stop() {
    if (pid_ <= 0) return -1;
    kill(-pid_, SIGINT);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~Child() {
    if (pid_ > 0) stop();
  }

 private:
  pid_t pid_ = -1;
};

std::vector<std::string> bagsIn(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".bag") out.push_back(e.path().string());
  return out;
}

}  // namespace

TEST(OwnDemo, StockRosbagRecordConditionsLikeOurRecorder) {
  ros::NodeHandle nh, pnh("~");
  std::string samples, out;
  ASSERT_TRUE(pnh.getParam("sample_bags", samples));
  ASSERT_TRUE(pnh.getParam("out_dir", out));
  fs::create_directories(out);
  test::TempDir tmp;
  const std::string run = test::trainTinyCheckpoint("pointmass", samples, tmp.path());

  PolicyClient policy("/");
  ASSERT_TRUE(policy.connect());
  ASSERT_TRUE(policy.load(run).success);

  // Stock rosbag record of the sim's topics, started before the episode.
  const std::string stock = out + "/stock.bag";
  Child record({"rosbag", "record", "-q", "-O", stock, "/sim/image", "/sim/action", "/sim/status",
                "__name:=stock_record"});
  // Connected, not only subscribed: frames published before that never reach the bags.
  ASSERT_TRUE(waitUntil([&] {
    return ssosil_testing::publishersConnected("/sim/image", "/stock_record") &&
           ssosil_testing::publishersConnected("/sim/status", "/stock_record") &&
           ssosil_testing::publishersConnected("/sim/image", "/sim/recorder");
  }));

  // The test controller: a constant push answering each observation, until done. It logs
  // what rosbag record must get (the sim's frames and status, its own actions) to know when
  // the recorder has it all.
  MessageLog<ssosil_msgs::EpisodeStatus> status;
  status.subscribe(nh, "/sim/status");
  MessageLog<sensor_msgs::Image> frames;
  frames.subscribe(nh, "/sim/image");
  std::vector<ssosil_msgs::Action> sent;
  ros::Publisher actions = nh.advertise<ssosil_msgs::Action>("/sim/action", 10);
  ros::ServiceClient reset = nh.serviceClient<ssosil_msgs::Reset>("/sim/reset");
  ASSERT_TRUE(reset.waitForExistence(ros::Duration(test::WAIT_S)));
  ASSERT_TRUE(waitUntil([&] {
    return ssosil_testing::publishersConnected("/sim/action", "/stock_record") &&
           ssosil_testing::publishersConnected("/sim/action", "/sim/sim_node") &&
           ssosil_testing::publishersConnected("/sim/image", ros::this_node::getName()) &&
           ssosil_testing::publishersConnected("/sim/status", ros::this_node::getName());
  }));
  ssosil_msgs::Reset srv;
  srv.request.task_id = 3;
  srv.request.seed = 777;
  ASSERT_TRUE(reset.call(srv) && srv.response.success) << srv.response.message;
  std::uint32_t answered = 0;  // observations before this step have their action
  for (;;) {
    const auto st = status.waitFor(0, [&](const ssosil_msgs::EpisodeStatus& s) {
      return s.episode == srv.response.episode && (s.done || s.step >= answered);
    });
    ASSERT_TRUE(st) << "no observation after step " << answered;
    if (st->done) break;
    ssosil_msgs::Action a;
    a.header.stamp = st->header.stamp;
    a.observation_seq = st->step;
    a.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
    a.continuous = {0.6f, -0.4f};
    actions.publish(a);
    sent.push_back(a);
    answered = st->step + 1;
  }
  ASSERT_TRUE(waitUntil([&] { return bagsIn(out + "/ours").size() == 1; }))
      << "our recorder wrote no bag";
  const std::string ours = bagsIn(out + "/ours")[0];
  // rosbag record subscribed before this test did: it has at least what the test has.
  const auto bytes = [](const auto& msgs) {
    long n = 0;
    for (const auto& m : msgs) n += ros::serialization::serializationLength(m);
    return n;
  };
  const long image_bytes = bytes(frames.all()), status_bytes = bytes(status.all()),
             action_bytes = bytes(sent);
  ASSERT_TRUE(waitUntil([&] {
    return ssosil_testing::bytesReceived("/stock_record", "/sim/image") >= image_bytes &&
           ssosil_testing::bytesReceived("/stock_record", "/sim/status") >= status_bytes &&
           ssosil_testing::bytesReceived("/stock_record", "/sim/action") >= action_bytes;
  })) << "rosbag record did not receive the episode: "
      << ssosil_testing::bytesReceived("/stock_record", "/sim/image") << " of " << image_bytes
      << " image bytes";
  record.stop();
  // The recorder may still be closing the bag (stock.bag.active) when the script exits.
  ASSERT_TRUE(waitUntil([&] { return fs::exists(stock) && !fs::exists(stock + ".active"); }, 30.0))
      << "rosbag record left no " << stock;

  auto by_ours = policy.setDemo(ours);
  ASSERT_TRUE(by_ours.success) << by_ours.message;
  const auto z_ours = policy.waitConditionings(policy.current().conditionings);
  ASSERT_TRUE(z_ours);
  auto by_path = policy.setDemo(stock);
  ASSERT_TRUE(by_path.success) << by_path.message;
  EXPECT_EQ(by_path.frames, by_ours.frames);
  EXPECT_EQ(by_path.task_id, 3) << "the task comes from the recorded status";
  const auto z_path = policy.waitConditionings(z_ours->conditionings + 1);
  ASSERT_TRUE(z_path);
  EXPECT_EQ(z_path->demo_source, stock);
  EXPECT_EQ(z_path->embedding, z_ours->embedding) << "stock bag by path and our bag must agree";

  // Played with a remap: no episode info, so it takes effect when its frames stop.
  const std::string play = "rosbag play -q -r 10 " + stock +
                           " /sim/image:=/demo/image --topics /sim/image --wait-for-subscribers";
  EXPECT_EQ(std::system(play.c_str()), 0) << play;
  const auto z_play = policy.waitConditionings(z_path->conditionings + 1);
  ASSERT_TRUE(z_play) << "the played demo was not taken: " << policy.current().last_error;
  EXPECT_EQ(z_play->demo_source, "topic /demo");
  EXPECT_EQ(z_play->demo_frames, by_ours.frames);
  EXPECT_EQ(z_play->embedding, z_ours->embedding) << "played stock bag and our bag must agree";

  // A played demo that stops after one frame is refused; the conditioning stays.
  ros::Publisher images = nh.advertise<sensor_msgs::Image>("/demo/image", 10);
  ASSERT_TRUE(waitUntil([&] { return images.getNumSubscribers() > 0; }));
  sensor_msgs::Image one;
  one.header.stamp = ros::Time::now();
  one.width = one.height = 64;
  one.encoding = "rgb8";
  one.step = 64 * 3;
  one.data.assign(64 * 64 * 3, 100);
  images.publish(one);
  ros::ServiceClient finish = nh.serviceClient<std_srvs::Trigger>("/policy/finish_demo");
  ASSERT_TRUE(finish.waitForExistence(ros::Duration(test::WAIT_S)));
  // Until the frame has arrived, finish_demo finds nothing gathered (and changes nothing).
  std_srvs::Trigger fin;
  ASSERT_TRUE(waitUntil([&] {
    return finish.call(fin) && fin.response.message.find("no demo frames") == std::string::npos;
  })) << fin.response.message;
  EXPECT_FALSE(fin.response.success);
  EXPECT_EQ(contains(fin.response.message, "single frame"), "");
  const auto after = policy.waitError("single frame");
  ASSERT_TRUE(after) << "the status never named the refusal: " << policy.current().last_error;
  EXPECT_EQ(after->conditionings, z_play->conditionings);
  EXPECT_EQ(after->embedding, z_ours->embedding);
  // Nothing gathered since: finish_demo says so.
  ASSERT_TRUE(finish.call(fin));
  EXPECT_FALSE(fin.response.success);
  EXPECT_EQ(contains(fin.response.message, "no demo frames"), "");
  fs::remove_all(out);
}

int main(int argc, char** argv) { return test::runNodeTests(argc, argv, "test_own_demo"); }
