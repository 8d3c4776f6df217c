// The robot file: its mapping between actions and a robot's commands both ways, its
// refusals, and demo bags whose actions are geometry_msgs/Twist or std_msgs/Float64MultiArray
// commands recorded with stock rosbag record.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <geometry_msgs/Twist.h>
#include <geometry_msgs/TwistStamped.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float64MultiArray.h>

#include "bag_fixtures.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/robot_config.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

using test::TempDir;

const char* TWIST_FILE = R"(
image_topic: /camera/image_raw
command:
  type: geometry_msgs/Twist
  topic: /cmd_vel
  dimensions:
    - {field: linear.x, scale: 0.5, limit: 0.4}
    - {field: angular.z, scale: 2.0}
)";

std::string errorOf(const std::string& yaml) {
  try {
    robotConfigFromYaml(yaml, "robot.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotConfig, TwistMappingGoesBothWays) {
  const RobotConfig r = robotConfigFromYaml(TWIST_FILE, "robot.yaml");
  EXPECT_EQ(r.image_topic, "/camera/image_raw");
  const CommandMapping& m = r.command;
  EXPECT_EQ(m.type, CommandType::Twist);
  EXPECT_EQ(m.topic, "/cmd_vel");
  EXPECT_EQ(m.actionDim(), 2);
  EXPECT_FALSE(m.discrete());
  const float action[2] = {0.5f, -0.25f};
  const auto command = m.toCommand(action);
  ASSERT_TRUE(command);
  EXPECT_EQ(*command, (std::vector<double>{0.25, 0, 0, 0, 0, -0.5}));
  std::string error;
  const auto back = m.toAction(*command, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(*back, (std::vector<float>{0.5f, -0.25f}));
  // The limit clips the command (0.5 * 1 > 0.4), never the action read back from a demo.
  const float full[2] = {1.f, 1.f};
  EXPECT_EQ(m.toCommand(full)->at(0), 0.4);
  EXPECT_EQ(m.toCommand(full)->at(5), 2.0);
}

TEST(RobotConfig, NonFiniteActionsGiveNoCommand) {
  const CommandMapping m = robotConfigFromYaml(TWIST_FILE).command;
  const float nan_action[2] = {std::numeric_limits<float>::quiet_NaN(), 0.f};
  EXPECT_FALSE(m.toCommand(nan_action));
  const float inf_action[2] = {0.f, std::numeric_limits<float>::infinity()};
  EXPECT_FALSE(m.toCommand(inf_action));
  EXPECT_EQ(m.zeroCommand(), std::vector<double>(6, 0.0));
}

TEST(RobotConfig, RecordedCommandsBeyondTheScaleOrNotFiniteAreRefused) {
  const CommandMapping m = robotConfigFromYaml(TWIST_FILE).command;
  std::string error;
  EXPECT_FALSE(m.toAction({0.6, 0, 0, 0, 0, 0}, &error));
  EXPECT_NE(error.find("linear.x 0.6"), std::string::npos) << error;
  EXPECT_NE(error.find("raise the scale"), std::string::npos) << error;
  EXPECT_FALSE(m.toAction({0, 0, 0, 0, 0, std::nan("")}, &error));
  EXPECT_NE(error.find("angular.z"), std::string::npos) << error;
  // Fields the model does not use (a base's linear.z) are ignored.
  const auto a = m.toAction({0.1, 0, 7.0, 0, 0, 0}, &error);
  ASSERT_TRUE(a) << error;
  EXPECT_FLOAT_EQ((*a)[0], 0.2f);
}

TEST(RobotConfig, Float64MultiArrayMapsIndices) {
  const CommandMapping m = robotConfigFromYaml(R"(
command:
  type: std_msgs/Float64MultiArray
  topic: /arm/command
  size: 4
  dimensions: [{index: 3, scale: 0.1}, {index: 0}]
)")
                               .command;
  EXPECT_EQ(m.slots, 4);
  const float action[2] = {-1.f, 0.5f};
  EXPECT_EQ(*m.toCommand(action), (std::vector<double>{0.5, 0, 0, -0.1}));
  std::string error;
  EXPECT_FALSE(m.toAction({0, 0, 0}, &error));
  EXPECT_NE(error.find("3 values, the robot file says 4"), std::string::npos) << error;
  EXPECT_EQ(m.slotName(3), "data[3]");
}

TEST(RobotConfig, DiscreteMovesAreOneCommandPerIndex) {
  const CommandMapping m = robotConfigFromYaml(R"(
command:
  type: geometry_msgs/Twist
  topic: /cmd_vel
  moves: [{}, {linear.y: 0.5}, {linear.y: -0.5}, {linear.x: -0.5}, {linear.x: 0.5}]
)")
                               .command;
  EXPECT_TRUE(m.discrete());
  EXPECT_EQ(m.actionDim(), 1);
  const float right = 4.f;
  EXPECT_EQ(*m.toCommand(&right), (std::vector<double>{0.5, 0, 0, 0, 0, 0}));
  const float outside = 5.f;
  EXPECT_FALSE(m.toCommand(&outside));
  const float fraction = 1.5f;
  EXPECT_FALSE(m.toCommand(&fraction));
  std::string error;
  EXPECT_EQ(*m.toAction({0, -0.5, 0, 0, 0, 0}, &error), std::vector<float>{2.f});
  EXPECT_FALSE(m.toAction({0.2, 0, 0, 0, 0, 0}, &error));
  EXPECT_NE(error.find("none of the robot file's 5 moves"), std::string::npos) << error;
  EXPECT_NO_THROW(m.checkModel(1, true, 5, "the checkpoint"));
  EXPECT_THROW(m.checkModel(1, true, 4, "the checkpoint"), ConfigError);
  EXPECT_THROW(m.checkModel(2, false, 0, "the checkpoint"), ConfigError);
}

TEST(RobotConfig, ModelWithOtherDimensionsIsRefused) {
  const CommandMapping m = robotConfigFromYaml(TWIST_FILE).command;
  EXPECT_NO_THROW(m.checkModel(2, false, 0, "the checkpoint"));
  try {
    m.checkModel(3, false, 0, "the checkpoint");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("maps 2 action dimension(s), the checkpoint has 3"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(m.checkModel(1, true, 5, "the checkpoint"), ConfigError);
}

TEST(RobotConfig, BadFilesNameTheKey) {
  const std::string base = "command:\n  type: geometry_msgs/Twist\n  topic: /cmd_vel\n";
  struct Case {
    std::string yaml;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {base + "  dimensions: [{field: linear.w}]", "dimensions[0].field: 'linear.w' is no Twist"},
      {base + "  dimensions: [{field: linear.x}, {field: linear.x}]", "linear.x is mapped twice"},
      {base + "  dimensions: [{field: linear.x, scale: 0}]", "dimensions[0].scale: must be > 0"},
      {base + "  dimensions: [{field: linear.x, scale: 1, limit: 2}]", "limit: must be in"},
      {base + "  dimensions: [{field: linear.x, gain: 1}]", "dimensions[0].gain: unknown key"},
      {base, "dimensions (continuous actions) or moves (discrete) missing"},
      {base + "  moves: [{}, {linear.q: 1}]", "moves[1].linear.q: no Twist field"},
      {base + "  moves: [{}, {}]", "moves[1]: the same command as moves[0]"},
      {"command:\n  type: geometry_msgs/Pose\n  topic: /x\n  dimensions: [{field: linear.x}]",
       "command.type: 'geometry_msgs/Pose' is not"},
      {"command:\n  type: std_msgs/Float64MultiArray\n  topic: /x\n  size: 2\n"
       "  dimensions: [{index: 2}]",
       "index: 2 is outside the array's size 2"},
      {"command:\n  type: std_msgs/Float64MultiArray\n  topic: /x\n  dimensions: [{index: 0}]",
       "command.size: missing"},
      {"camera: /x\n" + base + "  dimensions: [{field: linear.x}]", "camera: unknown key"},
      {"command:\n  type: geometry_msgs/Twist\n  dimensions: [{field: linear.x}]",
       "command.topic: missing"},
      // YAML allows a list as a key (found by the fuzzer: yaml-cpp's conversion escaped).
      {base + "  ? [a, b]\n  : 1\n", "command: a key that is not a name"},
      {base + "  moves: [{}, {[linear.x]: 1}]", "moves[1]: a key that is not a name"},
  };
  for (const Case& c : cases) {
    const std::string error = errorOf(c.yaml);
    EXPECT_NE(error.find(c.expect), std::string::npos) << c.yaml << "\n-> " << error;
    EXPECT_EQ(error.rfind("robot.yaml: ", 0), 0u) << error;
  }
  EXPECT_THROW(loadRobotConfig("/nonexistent/robot.yaml"), ConfigError);
}

// --- demo bags of a robot's topics ---------------------------------------------------------

// Frame k: 2x2 rgb8, every byte k; received at 1 + 0.1 k s.
void writeFrame(rosbag::Bag& bag, const std::string& topic, int k) {
  sensor_msgs::Image img;
  img.header.stamp = ros::Time(1.0 + 0.1 * k);
  img.width = img.height = 2;
  img.encoding = "rgb8";
  img.step = 6;
  img.data.assign(12, static_cast<std::uint8_t>(k));
  bag.write(topic, img.header.stamp, img);
}

geometry_msgs::Twist twist(double x, double z) {
  geometry_msgs::Twist t;
  t.linear.x = x;
  t.angular.z = z;
  return t;
}

DatasetLoadOptions withRobot(const char* yaml) {
  DatasetLoadOptions o;
  const RobotConfig r = robotConfigFromYaml(yaml);
  o.topics.image = r.image_topic;
  o.topics.action = r.command.topic;
  o.topics.command = r.command;
  return o;
}

std::string loadError(const std::string& dir, const DatasetLoadOptions& o) {
  try {
    DemoDataset::load(dir, o);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotCommandBag, TwistCommandsPairWithTheLatestFrameBeforeThem) {
  TempDir dir;
  {
    rosbag::Bag bag(dir.file("teleop.bag"), rosbag::bagmode::Write);
    // Frame 0 comes before the teleoperator's first command: left out. Frames 1..5 each
    // get the command received after them; frame 3 none (the one of frame 2 is held);
    // frame 4 two (the later counts); frame 6 is the observation the last command led to;
    // frame 7 comes after: left out.
    for (int k = 0; k < 8; ++k) writeFrame(bag, "/camera/image_raw", k);
    auto at = [](int k) { return ros::Time(1.0 + 0.1 * k + 0.02); };
    bag.write("/cmd_vel", at(1), twist(0.1, 0.0));
    bag.write("/cmd_vel", at(2), twist(0.2, 1.0));
    bag.write("/cmd_vel", at(4), twist(-0.5, 0.0));
    bag.write("/cmd_vel", at(4) + ros::Duration(0.03), twist(-0.3, -2.0));
    bag.write("/cmd_vel", at(5), twist(0.0, 0.5));
  }
  const DemoDataset ds = DemoDataset::load(dir.path(), withRobot(TWIST_FILE));
  ASSERT_EQ(ds.numEpisodes(), 1u);
  EXPECT_EQ(ds.env(), "pointmass");
  EXPECT_EQ(ds.actionDim(), 2);
  const DemoEpisode& e = ds.episode(0);
  ASSERT_EQ(e.num_frames, 6);  // frames 1..6
  for (int t = 0; t < 6; ++t) EXPECT_EQ(ds.frame(0, t)[0], t + 1) << t;
  const std::vector<std::vector<float>> expected = {
      {0.2f, 0.f}, {0.4f, 0.5f}, {0.4f, 0.5f}, {-0.6f, -1.f}, {0.f, 0.25f}};
  for (int t = 0; t < 5; ++t) {
    EXPECT_FLOAT_EQ(ds.action(0, t)[0], expected[t][0]) << t;
    EXPECT_FLOAT_EQ(ds.action(0, t)[1], expected[t][1]) << t;
  }
  EXPECT_FALSE(e.verified);
}

// Frame `value` (2x2 rgb8) taken at `stamp`, received by the bag at `received`.
void writeFrameAt(rosbag::Bag& bag, int value, double stamp, double received) {
  sensor_msgs::Image img;
  img.header.stamp = ros::Time(stamp);
  img.width = img.height = 2;
  img.encoding = "rgb8";
  img.step = 6;
  img.data.assign(12, static_cast<std::uint8_t>(value));
  bag.write("/camera/image_raw", ros::Time(received), img);
}

// The stand-in's case: the recorder gets a latched frame of before the episode, and the
// first command (an answer to frame 0) before frame 0 itself: paired by the frames' stamps,
// the command still belongs to frame 0 and the latched frame stays out.
TEST(RobotCommandBag, ACommandReceivedBeforeItsFrameStillPairsWithIt) {
  TempDir dir;
  {
    rosbag::Bag bag(dir.file("teleop.bag"), rosbag::bagmode::Write);
    writeFrameAt(bag, 9, 0.2, 0.99);  // latched: taken long before
    for (int k = 0; k < 4; ++k) writeFrameAt(bag, k, 1.0 + 0.1 * k, 1.01 + 0.1 * k);
    bag.write("/cmd_vel", ros::Time(1.005), twist(0.1, 0.0));  // before frame 0 arrives
    bag.write("/cmd_vel", ros::Time(1.12), twist(0.2, 0.0));
    bag.write("/cmd_vel", ros::Time(1.22), twist(0.3, 0.0));
  }
  const DemoDataset ds = DemoDataset::load(dir.path(), withRobot(TWIST_FILE));
  const DemoEpisode& e = ds.episode(0);
  ASSERT_EQ(e.num_frames, 4);  // frames 0..3, not the latched one
  for (int t = 0; t < 4; ++t) EXPECT_EQ(ds.frame(0, t)[0], t) << t;
  for (int t = 0; t < 3; ++t) EXPECT_FLOAT_EQ(ds.action(0, t)[0], 0.2f * (t + 1)) << t;
}

// Stamps of another clock (a camera host 100 s ahead) cannot be compared with the bag's
// receive times: commands pair by when the bag received the frames.
TEST(RobotCommandBag, StampsOfAnotherClockFallBackToReceiveTimes) {
  TempDir dir;
  {
    rosbag::Bag bag(dir.file("teleop.bag"), rosbag::bagmode::Write);
    for (int k = 0; k < 3; ++k) writeFrameAt(bag, k, 101.0 + 0.1 * k, 1.01 + 0.1 * k);
    bag.write("/cmd_vel", ros::Time(1.02), twist(0.1, 0.0));
    bag.write("/cmd_vel", ros::Time(1.12), twist(0.2, 0.0));
  }
  const DemoDataset ds = DemoDataset::load(dir.path(), withRobot(TWIST_FILE));
  ASSERT_EQ(ds.episode(0).num_frames, 3);
  EXPECT_FLOAT_EQ(ds.action(0, 0)[0], 0.2f);
  EXPECT_FLOAT_EQ(ds.action(0, 1)[0], 0.4f);
}

TEST(RobotCommandBag, Float64MultiArrayAndTwistStampedCommandsAreRead) {
  TempDir dir;
  {
    rosbag::Bag bag(dir.file("arm.bag"), rosbag::bagmode::Write);
    for (int k = 0; k < 3; ++k) writeFrame(bag, "/cam", k);
    for (int k = 0; k < 2; ++k) {
      std_msgs::Float64MultiArray a;
      a.data = {0.25 * k, 0.0, 9.0};
      bag.write("/arm/command", ros::Time(1.05 + 0.1 * k), a);
    }
  }
  const DemoDataset ds = DemoDataset::load(dir.path(), withRobot(R"(
image_topic: /cam
command:
  type: std_msgs/Float64MultiArray
  topic: /arm/command
  size: 3
  dimensions: [{index: 0, scale: 0.5}, {index: 1}]
)"));
  ASSERT_EQ(ds.episode(0).num_frames, 3);
  EXPECT_FLOAT_EQ(ds.action(0, 1)[0], 0.5f);

  TempDir stamped;
  {
    rosbag::Bag bag(stamped.file("base.bag"), rosbag::bagmode::Write);
    for (int k = 0; k < 3; ++k) writeFrame(bag, "/camera/image_raw", k);
    geometry_msgs::TwistStamped t;
    t.twist = twist(0.25, 0.0);
    bag.write("/cmd_vel", ros::Time(1.05), t);
  }
  std::string yaml = TWIST_FILE;
  yaml.replace(yaml.find("geometry_msgs/Twist"), 19, "geometry_msgs/TwistStamped");
  const DemoDataset ds2 = DemoDataset::load(stamped.path(), withRobot(yaml.c_str()));
  ASSERT_EQ(ds2.episode(0).num_frames, 2);
  EXPECT_FLOAT_EQ(ds2.action(0, 0)[0], 0.5f);
}

TEST(RobotCommandBag, MissingOrForeignCommandTopicsAndBadValuesAreNamed) {
  TempDir dir;
  const DatasetLoadOptions o = withRobot(TWIST_FILE);
  {
    rosbag::Bag bag(dir.file("a.bag"), rosbag::bagmode::Write);
    for (int k = 0; k < 3; ++k) writeFrame(bag, "/camera/image_raw", k);
    bag.write("/teleop/cmd_vel", ros::Time(1.05), twist(0.1, 0));
  }
  std::string error = loadError(dir.path(), o);
  EXPECT_NE(error.find("no command topic /cmd_vel"), std::string::npos) << error;
  EXPECT_NE(error.find("/teleop/cmd_vel"), std::string::npos) << error;
  {
    rosbag::Bag bag(dir.file("a.bag"), rosbag::bagmode::Write);
    for (int k = 0; k < 3; ++k) writeFrame(bag, "/camera/image_raw", k);
    std_msgs::Float64MultiArray a;
    a.data = {1.0};
    bag.write("/cmd_vel", ros::Time(1.05), a);
  }
  error = loadError(dir.path(), o);
  EXPECT_NE(error.find("/cmd_vel is std_msgs/Float64MultiArray, the robot file says "
                       "geometry_msgs/Twist"),
            std::string::npos)
      << error;
  {
    rosbag::Bag bag(dir.file("a.bag"), rosbag::bagmode::Write);
    for (int k = 0; k < 3; ++k) writeFrame(bag, "/camera/image_raw", k);
    bag.write("/cmd_vel", ros::Time(1.05), twist(0.1, 0));
    bag.write("/cmd_vel", ros::Time(1.15), twist(0.1, std::nan("")));
  }
  error = loadError(dir.path(), o);
  EXPECT_NE(error.find("a.bag: /cmd_vel command 1: angular.z is"), std::string::npos) << error;
  {
    rosbag::Bag bag(dir.file("a.bag"), rosbag::bagmode::Write);
    bag.write("/cmd_vel", ros::Time(0.5), twist(0.1, 0));
    for (int k = 0; k < 3; ++k) writeFrame(bag, "/camera/image_raw", k);
  }
  error = loadError(dir.path(), o);
  EXPECT_NE(error.find("no command on /cmd_vel after a frame on /camera/image_raw"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace ssosil_learning
