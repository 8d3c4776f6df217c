// policy_node in camera mode, as on a robot: no command before policy/start, one command per
// frame by the robot file's mapping (checked against the same policy run here), a zero
// command on stop and when frames stop, refused frames named, and the command publisher's
// zero for an action that has no command, and a zero command at shutdown (SIGINT).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <signal.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/Trigger.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bag_fixtures.h"
#include "policy_test_support.h"
#include "ssosil_learning/data/robot_config.h"
#include "ssosil_learning/policy/policy_runner.h"
#include "ssosil_learning/ros_glue/command_publisher.h"
#include "tiny_checkpoint.h"

namespace ssosil_learning {
namespace {

namespace fs = std::filesystem;
using test::PolicyClient;
using test::WAIT_S;
using test::waitUntil;

struct Fixture {
  test::TempDir tmp;
  std::string samples;
  std::string run;
  std::string demo;
  RobotConfig twist;
  RobotConfig array;
  RobotConfig compressed;
};
Fixture* fixture = nullptr;

class RobotPolicyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fixture = new Fixture();
    ros::NodeHandle pnh("~");
    ASSERT_TRUE(pnh.getParam("sample_bags", fixture->samples));
    std::string twist, array, compressed;
    ASSERT_TRUE(pnh.getParam("twist_robot", twist));
    ASSERT_TRUE(pnh.getParam("array_robot", array));
    ASSERT_TRUE(pnh.getParam("compressed_robot", compressed));
    fixture->compressed = loadRobotConfig(compressed);
    fixture->twist = loadRobotConfig(twist);
    fixture->array = loadRobotConfig(array);
    fixture->run = test::trainTinyCheckpoint("pointmass", fixture->samples, fixture->tmp.path());
    for (const auto& e : fs::directory_iterator(fixture->samples + "/pointmass"))
      if (e.path().extension() == ".bag") fixture->demo = e.path().string();
  }
  static void TearDownTestSuite() {
    delete fixture;
    fixture = nullptr;
  }
};

// A square camera frame whose pixels depend on k (so successive actions differ).
sensor_msgs::Image frame(int k, int side = 32, const std::string& encoding = "rgb8") {
  sensor_msgs::Image img;
  img.header.stamp = ros::Time::now();
  img.header.frame_id = "camera";
  img.width = img.height = static_cast<std::uint32_t>(side);
  img.encoding = encoding;
  const int channels = encoding == "mono8" ? 1 : 3;
  img.step = static_cast<std::uint32_t>(side * channels);
  img.data.resize(static_cast<std::size_t>(img.step) * side);
  for (std::size_t i = 0; i < img.data.size(); ++i)
    img.data[i] = static_cast<std::uint8_t>((i * 7 + static_cast<std::size_t>(k) * 31) % 251);
  return img;
}

// `img` (rgb8) compressed as a camera driver's compressed transport sends it.
sensor_msgs::CompressedImage compress(const sensor_msgs::Image& img, const std::string& ext) {
  cv::Mat rgb(static_cast<int>(img.height), static_cast<int>(img.width), CV_8UC3,
              const_cast<std::uint8_t*>(img.data.data()), img.step);
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  sensor_msgs::CompressedImage c;
  c.header = img.header;
  c.format = "rgb8; " + ext.substr(1) + " compressed bgr8";
  EXPECT_TRUE(cv::imencode(ext, bgr, c.data));
  return c;
}

// The same policy in this process: what the node must have computed for each frame.
std::unique_ptr<PolicyRunner> referenceRunner() {
  PolicyRunnerConfig c;
  c.checkpoint = fixture->run;
  c.threads = 1;
  auto r = std::make_unique<PolicyRunner>(c);
  r->setDemoFromBag(fixture->demo);
  r->resetEpisode();
  return r;
}

bool call(ros::NodeHandle& nh, const std::string& name, std::string* message = nullptr) {
  ros::ServiceClient c = nh.serviceClient<std_srvs::Trigger>(name);
  EXPECT_TRUE(c.waitForExistence(ros::Duration(WAIT_S))) << name;
  std_srvs::Trigger srv;
  EXPECT_TRUE(c.call(srv)) << name;
  if (message) *message = srv.response.message;
  return srv.response.success;
}

bool isZero(const geometry_msgs::Twist& t) {
  return t.linear.x == 0 && t.linear.y == 0 && t.linear.z == 0 && t.angular.x == 0 &&
         t.angular.y == 0 && t.angular.z == 0;
}

// The test's side of a node under test: the camera it publishes and the commands it logs,
// connected both ways before the test goes on.
template <class Command, class Image = sensor_msgs::Image>
struct Rig {
  test::MessageLog<Command> commands;
  ros::Publisher camera;

  bool connect(ros::NodeHandle& nh, const std::string& command_topic,
               const std::string& camera_topic) {
    commands.subscribe(nh, command_topic);
    camera = nh.advertise<Image>(camera_topic, 10);
    return waitUntil([&] {
      return camera.getNumSubscribers() > 0 && commands.subscriber().getNumPublishers() > 0;
    });
  }
};

// The /compressed node's commands and its camera on the compressed transport.
using CompressedRig = Rig<std_msgs::Float64MultiArray, sensor_msgs::CompressedImage>;
bool connectCompressed(ros::NodeHandle& nh, CompressedRig& rig) {
  return rig.connect(nh, fixture->compressed.command.topic,
                     fixture->compressed.image_topic + "/compressed");
}

// Conditions the node at `ns` on the sample demo, loading the tiny checkpoint first.
void loadAndCondition(PolicyClient& policy) {
  ASSERT_TRUE(policy.connect());
  const auto loaded = policy.load(fixture->run);
  ASSERT_TRUE(loaded.success) << loaded.message;
  const auto demo = policy.setDemo(fixture->demo);
  ASSERT_TRUE(demo.success) << demo.message;
}

// Runs before the /array node is conditioned (tests run in the order written).
TEST_F(RobotPolicyTest, StartBeforeACheckpointAndADemoIsRefused) {
  ros::NodeHandle nh;
  PolicyClient policy("/array");
  ASSERT_TRUE(policy.connect());
  ASSERT_FALSE(policy.current().loaded) << "this test must run before the others load /array";
  std::string message;
  EXPECT_FALSE(call(nh, "/array/policy/start", &message));
  EXPECT_EQ(test::contains(message, "no checkpoint loaded"), "");
  const auto loaded = policy.load(fixture->run);
  ASSERT_TRUE(loaded.success) << loaded.message;
  EXPECT_FALSE(call(nh, "/array/policy/start", &message));
  EXPECT_EQ(test::contains(message, "not conditioned"), "");
}

TEST_F(RobotPolicyTest, TwistCommandsFollowTheMappingOnlyBetweenStartAndStop) {
  ros::NodeHandle nh;
  PolicyClient policy("/twist");
  loadAndCondition(policy);
  Rig<geometry_msgs::Twist> rig;
  ASSERT_TRUE(rig.connect(nh, fixture->twist.command.topic, fixture->twist.image_topic));
  auto& commands = rig.commands;
  ros::Publisher& camera = rig.camera;

  // Before start: frames arrive (the status counts them), no command goes out.
  for (int k = 0; k < 3; ++k) camera.publish(frame(100 + k));
  const auto seen =
      policy.status.waitFor([](const ssosil_msgs::PolicyStatus& s) { return s.frames >= 3; });
  ASSERT_TRUE(seen) << "the node never counted the frames";
  EXPECT_EQ(seen->mode, "camera");
  EXPECT_FALSE(seen->episode_running);
  EXPECT_EQ(commands.size(), 0u) << "a command before policy/start";

  // Not synchronisation: the pre-start frames must be older than ~frame_timeout (0.5 s), so
  // that start does not act on them as the current view.
  ros::WallDuration(0.6).sleep();
  std::string message;
  ASSERT_TRUE(call(nh, "/twist/policy/start", &message)) << message;
  // One command per frame, the action of the same policy run here mapped by the robot file.
  auto reference = referenceRunner();
  std::vector<std::vector<double>> expected;
  for (int k = 0; k < 5; ++k) {
    const sensor_msgs::Image f = frame(k);
    const std::size_t before = commands.size();
    camera.publish(f);
    ASSERT_TRUE(commands.waitFor(before, [](const geometry_msgs::Twist& t) { return !isZero(t); }))
        << "no command for frame " << k;
    const PolicyAction a = reference->act(f.data.data(), 32, 32);
    ASSERT_TRUE(a) << a.error;
    expected.push_back(*fixture->twist.command.toCommand(a.continuous.data()));
  }
  // A stall of this machine beyond ~frame_timeout adds zero commands, never other ones.
  std::vector<geometry_msgs::Twist> got;
  for (const geometry_msgs::Twist& t : commands.all())
    if (!isZero(t)) got.push_back(t);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].linear.x, expected[i][0], 1e-5) << i;
    EXPECT_NEAR(got[i].angular.z, expected[i][5], 1e-5) << i;
    EXPECT_LE(std::abs(got[i].linear.x), 0.3) << "linear.x beyond its limit";
    EXPECT_LE(std::abs(got[i].angular.z), 2.0);
    EXPECT_EQ(got[i].linear.y, 0.0);
  }

  // Frames stop: one zero command after ~frame_timeout, reported in the status.
  const std::size_t before_loss = commands.size();
  const auto zero = commands.waitFor(before_loss, isZero, 5.0);
  ASSERT_TRUE(zero) << "no zero command after the frames stopped";
  EXPECT_TRUE(policy.status.waitLatest(
      [](const ssosil_msgs::PolicyStatus& s) { return s.frames_lost && s.episode_running; }));
  // Frames again: commands again.
  const std::size_t before_resume = commands.size();
  camera.publish(frame(50));
  ASSERT_TRUE(commands.waitForNext(before_resume)) << "no command once frames came back";

  // Stop: a zero command, and frames no longer move the robot.
  const std::size_t before_stop = commands.size();
  ASSERT_TRUE(call(nh, "/twist/policy/stop", &message)) << message;
  const auto stopped = commands.waitForNext(before_stop);
  ASSERT_TRUE(stopped) << "no command on stop";
  EXPECT_TRUE(isZero(*stopped));
  const auto after = policy.status.waitLatest(
      [](const ssosil_msgs::PolicyStatus& s) { return !s.episode_running; });
  ASSERT_TRUE(after);
  const std::uint32_t frames_at_stop = after->frames;
  camera.publish(frame(51));
  ASSERT_TRUE(policy.status.waitFor([&](const ssosil_msgs::PolicyStatus& s) {
    return s.frames > frames_at_stop;
  })) << "the frame after stop was never counted";
  EXPECT_EQ(commands.size(), before_stop + 1) << "a command after stop";
  EXPECT_EQ(after->command_type, "geometry_msgs/Twist");
  EXPECT_EQ(after->command_topic, fixture->twist.command.topic);
}

TEST_F(RobotPolicyTest, RefusedFramesAreNamedAndMoveNothing) {
  ros::NodeHandle nh;
  PolicyClient policy("/twist");
  loadAndCondition(policy);
  Rig<geometry_msgs::Twist> rig;
  ASSERT_TRUE(rig.connect(nh, fixture->twist.command.topic, fixture->twist.image_topic));
  auto& commands = rig.commands;
  ros::Publisher& camera = rig.camera;
  std::string message;
  ASSERT_TRUE(call(nh, "/twist/policy/start", &message)) << message;
  const std::size_t n0 = commands.size();  // the start may act on a current frame

  camera.publish(frame(1, 32, "mono8"));
  auto s = policy.status.waitFor(
      [](const ssosil_msgs::PolicyStatus& st) { return !st.last_error.empty(); });
  ASSERT_TRUE(s) << "a mono8 frame was not refused";
  EXPECT_EQ(test::contains(s->last_error, "encoding 'mono8' is no colour image"), "");
  EXPECT_EQ(test::contains(s->last_error, fixture->twist.image_topic), "");

  sensor_msgs::Image wide = frame(2);
  wide.width = 48;
  wide.step = 48 * 3;
  wide.data.resize(static_cast<std::size_t>(wide.step) * wide.height);
  camera.publish(wide);
  s = policy.status.waitFor([](const ssosil_msgs::PolicyStatus& st) {
    return st.last_error.find("48x32") != std::string::npos;
  });
  ASSERT_TRUE(s) << "a 48x32 frame was not refused";
  EXPECT_EQ(test::contains(s->last_error, "square"), "");
  // Only zero commands went out since (the camera counts as lost: no frame was taken).
  for (std::size_t i = n0; i < commands.size(); ++i) EXPECT_TRUE(isZero(commands.all()[i]));
  ASSERT_TRUE(call(nh, "/twist/policy/stop", &message)) << message;
}

TEST_F(RobotPolicyTest, Float64MultiArrayCommandsFollowTheIndicesAndScales) {
  ros::NodeHandle nh;
  PolicyClient policy("/array");
  loadAndCondition(policy);
  Rig<std_msgs::Float64MultiArray> rig;
  ASSERT_TRUE(rig.connect(nh, fixture->array.command.topic, "/array_cam/image"));
  auto& commands = rig.commands;
  ros::Publisher& camera = rig.camera;
  std::string message;
  ASSERT_TRUE(call(nh, "/array/policy/start", &message)) << message;
  auto reference = referenceRunner();
  const sensor_msgs::Image f = frame(7);
  camera.publish(f);
  const auto got = commands.waitFor(0, [](const std_msgs::Float64MultiArray& m) {
    return m.data != std::vector<double>(3, 0.0);
  });
  ASSERT_TRUE(got) << "no command";
  const PolicyAction a = reference->act(f.data.data(), 32, 32);
  ASSERT_EQ(got->data.size(), 3u);
  EXPECT_NEAR(got->data[0], 0.2 * a.continuous[0], 1e-5);
  EXPECT_NEAR(got->data[1], 0.2 * a.continuous[1], 1e-5);
  EXPECT_EQ(got->data[2], 0.0);
  // Frames stop: a zero command after ~frame_timeout; frames again: commands again.
  const std::vector<double> stop_command(3, 0.0);
  const auto lost = commands.waitFor(
      0, [&](const std_msgs::Float64MultiArray& m) { return m.data == stop_command; }, 5.0);
  ASSERT_TRUE(lost) << "no zero command after the frames stopped";
  const std::size_t before_resume = commands.size();
  camera.publish(frame(8));
  const auto resumed = commands.waitFor(
      before_resume, [&](const std_msgs::Float64MultiArray& m) { return m.data != stop_command; });
  ASSERT_TRUE(resumed) << "no command once frames came back";
  const std::size_t before_stop = commands.size();
  ASSERT_TRUE(call(nh, "/array/policy/stop", &message)) << message;
  const auto zero = commands.waitForNext(before_stop);
  ASSERT_TRUE(zero);
  EXPECT_EQ(zero->data, stop_command);
}

TEST_F(RobotPolicyTest, CompressedFramesAreDecodedAndBadOnesRefused) {
  ros::NodeHandle nh;
  PolicyClient policy("/compressed");
  loadAndCondition(policy);
  CompressedRig rig;
  ASSERT_TRUE(connectCompressed(nh, rig));
  auto& commands = rig.commands;
  ros::Publisher& camera = rig.camera;
  std::string message;
  ASSERT_TRUE(call(nh, "/compressed/policy/start", &message)) << message;
  EXPECT_EQ(test::contains(message, "/compressed_cam/image/compressed"), "");
  // PNG is lossless: the command is the reference policy's action on the same pixels.
  auto reference = referenceRunner();
  const sensor_msgs::Image f = frame(9);
  camera.publish(compress(f, ".png"));
  const auto got = commands.waitFor(0, [](const std_msgs::Float64MultiArray& m) {
    return m.data != std::vector<double>(2, 0.0);
  });
  ASSERT_TRUE(got) << "no command for a PNG frame";
  const PolicyAction a = reference->act(f.data.data(), 32, 32);
  ASSERT_TRUE(a) << a.error;
  ASSERT_EQ(got->data.size(), 2u);
  EXPECT_NEAR(got->data[0], a.continuous[0], 1e-5);
  EXPECT_NEAR(got->data[1], a.continuous[1], 1e-5);
  // JPEG (lossy) is taken too.
  const std::size_t before_jpeg = commands.size();
  camera.publish(compress(frame(10), ".jpg"));
  ASSERT_TRUE(commands.waitForNext(before_jpeg)) << "no command for a JPEG frame";

  // Undecodable bytes and a non-square picture are named; they move nothing.
  const std::size_t n0 = commands.size();
  sensor_msgs::CompressedImage junk = compress(frame(11), ".png");
  junk.data.assign(64, 0x5a);
  camera.publish(junk);
  auto s = policy.status.waitFor([](const ssosil_msgs::PolicyStatus& st) {
    return st.last_error.find("cannot decode") != std::string::npos;
  });
  ASSERT_TRUE(s) << "undecodable bytes were not refused";
  EXPECT_EQ(test::contains(s->last_error, "/compressed_cam/image/compressed"), "");
  sensor_msgs::Image wide = frame(12);
  wide.width = 48;
  wide.step = 48 * 3;
  wide.data.resize(static_cast<std::size_t>(wide.step) * wide.height);
  camera.publish(compress(wide, ".jpg"));
  s = policy.status.waitFor([](const ssosil_msgs::PolicyStatus& st) {
    return st.last_error.find("48x32") != std::string::npos;
  });
  ASSERT_TRUE(s) << "a 48x32 compressed frame was not refused";
  for (std::size_t i = n0; i < commands.size(); ++i)
    EXPECT_EQ(commands.all()[i].data, std::vector<double>(2, 0.0));
  ASSERT_TRUE(call(nh, "/compressed/policy/stop", &message)) << message;
}

TEST_F(RobotPolicyTest, AnActionWithoutACommandSendsZeroInstead) {
  ros::NodeHandle nh;
  const std::string topic = "/nan_test/cmd_vel";
  CommandMapping m = fixture->twist.command;
  m.topic = topic;
  CommandPublisher pub(nh, m, "", false, 2);
  test::MessageLog<geometry_msgs::Twist> commands;
  commands.subscribe(nh, topic);
  ASSERT_TRUE(waitUntil([&] { return pub.numSubscribers() > 0; }));
  PolicyAction nan;
  nan.ok = true;
  nan.continuous = {std::numeric_limits<float>::quiet_NaN(), 0.5f};
  EXPECT_FALSE(pub.publish(nan, std_msgs::Header()));
  const auto got = commands.waitForNext(0);
  ASSERT_TRUE(got);
  EXPECT_TRUE(isZero(*got)) << "a NaN action reached the robot";
  PolicyAction ok = nan;
  ok.continuous = {1.f, -0.25f};
  EXPECT_TRUE(pub.publish(ok, std_msgs::Header()));
  const auto second = commands.waitForNext(1);
  ASSERT_TRUE(second);
  EXPECT_DOUBLE_EQ(second->linear.x, 0.3);
  EXPECT_DOUBLE_EQ(second->angular.z, -0.5);
}

// Last: it ends the /compressed node. SIGINT (roslaunch's shutdown, Ctrl-C) while driving
// sends a zero command before the node goes.
TEST_F(RobotPolicyTest, ShutdownWhileDrivingSendsAZeroCommand) {
  ros::NodeHandle nh;
  PolicyClient policy("/compressed");
  loadAndCondition(policy);
  CompressedRig rig;
  ASSERT_TRUE(connectCompressed(nh, rig));
  std::string message;
  ASSERT_TRUE(call(nh, "/compressed/policy/start", &message)) << message;
  const std::size_t before = rig.commands.size();
  rig.camera.publish(compress(frame(13), ".png"));
  ASSERT_TRUE(rig.commands.waitFor(before, [](const std_msgs::Float64MultiArray& m) {
    return m.data != std::vector<double>(2, 0.0);
  })) << "no command to interrupt";
  const int pid = ssosil_testing::pidOf("/compressed/policy_node");
  ASSERT_GT(pid, 0);
  const std::size_t before_kill = rig.commands.size();
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  // (A command of the start's current frame may still come first.)
  const auto zero = rig.commands.waitFor(before_kill, [](const std_msgs::Float64MultiArray& m) {
    return m.data == std::vector<double>(2, 0.0);
  });
  ASSERT_TRUE(zero) << "no zero command at shutdown";
  ASSERT_TRUE(waitUntil([] { return ssosil_testing::pidOf("/compressed/policy_node") < 0; }))
      << "the node did not end on SIGINT";
  EXPECT_EQ(rig.commands.all().back().data, std::vector<double>(2, 0.0))
      << "the last command the robot got was not a stop";
}

}  // namespace
}  // namespace ssosil_learning

int main(int argc, char** argv) {
  return ssosil_testing::runNodeTests(argc, argv, "test_robot_policy");
}
