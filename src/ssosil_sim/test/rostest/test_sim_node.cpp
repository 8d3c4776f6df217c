// Node tests of sim_node (run by sim_node.test): a pointmass sim in /sim and a pinpad sim in
// /pinpad, both in lockstep under sim time. In lockstep the sim publishes a status only in
// answer to a reset or an action (a new step or a rejection), so every action below is
// followed by exactly one new status, which the tests wait for.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/SimState.h>
#include <ssosil_testing/node_test.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

namespace ssosil_sim {
namespace {

using ssosil_testing::MessageLog;
using ssosil_testing::WAIT_S;
using ssosil_testing::waitUntil;

using Status = ssosil_msgs::EpisodeStatus;

ssosil_msgs::Action continuousAction(std::uint32_t seq, std::vector<float> values) {
  ssosil_msgs::Action a;
  a.observation_seq = seq;
  a.type = ssosil_msgs::Action::TYPE_CONTINUOUS;
  a.continuous = std::move(values);
  return a;
}

ssosil_msgs::Action discreteAction(std::uint32_t seq, int index) {
  ssosil_msgs::Action a;
  a.observation_seq = seq;
  a.type = ssosil_msgs::Action::TYPE_DISCRETE;
  a.discrete = index;
  return a;
}

// Client of one sim_node namespace.
class SimClient {
 public:
  explicit SimClient(const std::string& ns) : nh_(ns) {
    status.subscribe(nh_, "status");
    images.subscribe(nh_, "image");
    camera_infos.subscribe(nh_, "camera_info");
    states.subscribe(nh_, "state");
    applied.subscribe(nh_, "action_applied");
    action_pub_ = nh_.advertise<ssosil_msgs::Action>("action", 100);
    reset_client_ = nh_.serviceClient<ssosil_msgs::Reset>("reset");
  }

  // Waits for the reset service and for every topic connection (the non-latched topics
  // would lose messages published before their connection is up).
  bool connect() {
    if (!ros::service::waitForService(nh_.resolveName("reset"), ros::Duration(WAIT_S)))
      return false;
    return waitUntil([this] {
      return action_pub_.getNumSubscribers() > 0 && status.subscriber().getNumPublishers() > 0 &&
             images.subscriber().getNumPublishers() > 0 &&
             camera_infos.subscriber().getNumPublishers() > 0 &&
             states.subscriber().getNumPublishers() > 0 &&
             applied.subscriber().getNumPublishers() > 0;
    });
  }

  std::string resolve(const std::string& name) const { return nh_.resolveName(name); }

  ssosil_msgs::Reset::Response callReset(int task_id, std::uint32_t seed) {
    ssosil_msgs::Reset srv;
    srv.request.task_id = task_id;
    srv.request.seed = seed;
    EXPECT_TRUE(reset_client_.call(srv)) << "reset service call failed";
    return srv.response;
  }

  // A successful reset: returns the status of its step 0.
  std::optional<Status> reset(int task_id, std::uint32_t seed) {
    const ssosil_msgs::Reset::Response res = callReset(task_id, seed);
    EXPECT_TRUE(res.success) << res.message;
    if (!res.success) return std::nullopt;
    auto s =
        status.waitFor(0, [&](const Status& m) { return m.episode == res.episode && m.step == 0; });
    EXPECT_TRUE(s) << "no step-0 status for episode " << res.episode;
    return s;
  }

  // Publishes an action and returns the status the sim publishes in answer to it.
  std::optional<Status> act(ssosil_msgs::Action action, const ros::Time& observation_stamp) {
    const std::size_t n = status.size();
    action.header.stamp = observation_stamp;
    action_pub_.publish(action);
    auto s = status.waitForNext(n);
    EXPECT_TRUE(s) << "no status after an action";
    return s;
  }
  void publishRaw(const ssosil_msgs::Action& action) { action_pub_.publish(action); }

  MessageLog<Status> status;
  MessageLog<sensor_msgs::Image> images;
  MessageLog<sensor_msgs::CameraInfo> camera_infos;
  MessageLog<ssosil_msgs::SimState> states;
  MessageLog<ssosil_msgs::Action> applied;

 private:
  ros::NodeHandle nh_;
  ros::Publisher action_pub_;
  ros::ServiceClient reset_client_;
};

// Expects `s` to be the status republished for a rejected action: one more rejection than
// `before`, everything else as it was.
void expectRejected(const std::optional<Status>& s, const Status& before) {
  ASSERT_TRUE(s);
  EXPECT_EQ(s->rejected_actions, before.rejected_actions + 1);
  EXPECT_EQ(s->clamped_actions, before.clamped_actions);
  EXPECT_EQ(s->episode, before.episode);
  EXPECT_EQ(s->task_id, before.task_id);
  EXPECT_EQ(s->step, before.step);
  EXPECT_EQ(s->done, before.done);
}

// ---------------------------------------------------------------------------------------
// Pointmass (/sim)

class PointMassSimTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::NodeHandle nh;
    sim_ = std::make_unique<SimClient>("/sim");
    clock_ = std::make_unique<MessageLog<rosgraph_msgs::Clock>>();
    clock_->subscribe(nh, "/clock");
    rosout_ = std::make_unique<MessageLog<rosgraph_msgs::Log>>();
    rosout_->subscribe(nh, "/rosout");  // rostest runs no rosout node, so no /rosout_agg
    // TransformListener shares the node's /tf subscription; this one tells when it is up.
    tf_probe_ = std::make_unique<MessageLog<tf2_msgs::TFMessage>>();
    tf_probe_->subscribe(nh, "/tf");
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
  }
  static void TearDownTestSuite() {
    tf_listener_.reset();
    tf_buffer_.reset();
    tf_probe_.reset();
    rosout_.reset();
    clock_.reset();
    sim_.reset();
  }
  void SetUp() override {
    ASSERT_TRUE(sim_->connect()) << "sim_node in /sim is not up";
    // Every node publishes /rosout: the log of the sim is connected once the subscription has
    // as many publishers as the master knows nodes (this one included).
    ros::V_string nodes;
    ASSERT_TRUE(waitUntil([&] {
      nodes.clear();  // getNodes appends
      return ros::master::getNodes(nodes) &&
             rosout_->subscriber().getNumPublishers() >= nodes.size() &&
             clock_->subscriber().getNumPublishers() > 0 &&
             tf_probe_->subscriber().getNumPublishers() > 0;
    })) << "publishers: /rosout "
        << rosout_->subscriber().getNumPublishers() << " of " << nodes.size() << " nodes, /clock "
        << clock_->subscriber().getNumPublishers() << ", /tf "
        << tf_probe_->subscriber().getNumPublishers();
  }

  static std::unique_ptr<SimClient> sim_;
  static std::unique_ptr<MessageLog<rosgraph_msgs::Clock>> clock_;
  static std::unique_ptr<MessageLog<rosgraph_msgs::Log>> rosout_;
  static std::unique_ptr<MessageLog<tf2_msgs::TFMessage>> tf_probe_;
  static std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  static std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
};

std::unique_ptr<SimClient> PointMassSimTest::sim_;
std::unique_ptr<MessageLog<rosgraph_msgs::Clock>> PointMassSimTest::clock_;
std::unique_ptr<MessageLog<rosgraph_msgs::Log>> PointMassSimTest::rosout_;
std::unique_ptr<MessageLog<tf2_msgs::TFMessage>> PointMassSimTest::tf_probe_;
std::unique_ptr<tf2_ros::Buffer> PointMassSimTest::tf_buffer_;
std::unique_ptr<tf2_ros::TransformListener> PointMassSimTest::tf_listener_;

// Must run first (gtest keeps declaration order): it needs a sim that was never reset.
TEST_F(PointMassSimTest, ActionBeforeAnyResetIsRejected) {
  // The status topic is latched: a reset before this test would have delivered one by now.
  ASSERT_EQ(sim_->status.size(), 0u) << "the sim was reset before this test ran";
  // Sequence 1, so that even delivered after the reset below it could not take a step.
  sim_->publishRaw(continuousAction(1, {0.f, 0.f}));
  // No status exists before the first reset; the sim's warning is the only acknowledgement.
  const std::string sim_name = sim_->resolve("sim_node");
  ASSERT_TRUE(rosout_->waitFor(0, [&](const rosgraph_msgs::Log& m) {
    return m.name == sim_name && m.msg.find("no episode running") != std::string::npos;
  })) << "sim_node did not report the rejection";

  const auto s = sim_->reset(0, 0);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->rejected_actions, 1u);
  EXPECT_EQ(s->step, 0u);
  EXPECT_EQ(s->episode, 1u);
}

TEST_F(PointMassSimTest, ResetWithValidTaskSucceeds) {
  const auto before = sim_->status.latest();
  const ssosil_msgs::Reset::Response res = sim_->callReset(3, 7);
  ASSERT_TRUE(res.success) << res.message;
  EXPECT_FALSE(res.task_name.empty());
  if (before) {
    EXPECT_EQ(res.episode, before->episode + 1);
  }
  const auto s = sim_->status.waitFor(
      0, [&](const Status& m) { return m.episode == res.episode && m.step == 0; });
  ASSERT_TRUE(s);
  EXPECT_EQ(s->env, "pointmass");
  EXPECT_EQ(s->task_id, 3);
  EXPECT_EQ(s->task_name, res.task_name);
  EXPECT_EQ(s->seed, 7u);
  EXPECT_EQ(s->max_steps, 50u);
  EXPECT_FALSE(s->done);

  const auto image = sim_->images.waitForStamp(s->header.stamp);
  ASSERT_TRUE(image) << "no image with the stamp of the reset observation";
  EXPECT_EQ(image->width, 64u);
  EXPECT_EQ(image->height, 64u);
  EXPECT_EQ(image->encoding, sensor_msgs::image_encodings::RGB8);
  EXPECT_EQ(image->step, 64u * 3u);
  EXPECT_EQ(image->data.size(), 64u * 64u * 3u);

  const auto info = sim_->camera_infos.waitForStamp(s->header.stamp);
  ASSERT_TRUE(info) << "no camera_info with the stamp of the reset observation";
  EXPECT_EQ(info->width, image->width);
  EXPECT_EQ(info->height, image->height);
  EXPECT_EQ(info->header.frame_id, image->header.frame_id);
  EXPECT_DOUBLE_EQ(info->K[2], 32.0);  // principal point at the image centre
  EXPECT_DOUBLE_EQ(info->K[5], 32.0);
  EXPECT_GT(info->K[0], 0.0);

  const auto state = sim_->states.waitForStamp(s->header.stamp);
  ASSERT_TRUE(state);
  EXPECT_EQ(state->episode, res.episode);
  EXPECT_EQ(state->task_id, 3);
  EXPECT_EQ(state->step, 0u);
  EXPECT_EQ(state->object_positions.size(), 2u);
}

// A node that subscribes after the observation was published (the sim waits in lockstep)
// still gets its image and camera_info, as with a latched topic. (Another process: a
// second subscription in this one would share the test's existing connection.)
TEST_F(PointMassSimTest, ALateSubscriberGetsTheLastObservation) {
  const ssosil_msgs::Reset::Response res = sim_->callReset(2, 11);
  ASSERT_TRUE(res.success) << res.message;
  const auto s = sim_->status.waitFor(
      0, [&](const Status& m) { return m.episode == res.episode && m.step == 0; });
  ASSERT_TRUE(s);
  ASSERT_TRUE(sim_->images.waitForStamp(s->header.stamp));
  ros::WallDuration(0.5).sleep();  // long after the publication
  const std::string want = "secs: " + std::to_string(s->header.stamp.sec) +
                           "\nnsecs: " + std::to_string(s->header.stamp.nsec);
  for (const std::string topic : {"/sim/image/header/stamp", "/sim/camera_info/header/stamp"}) {
    const std::string cmd = "timeout 20 rostopic echo -n 1 " + topic + " 2>/dev/null";
    const std::string out = ssosil_testing::runCommand(cmd).output;
    EXPECT_NE(out.find(want), std::string::npos) << topic << ": got '" << out << "'";
  }
}

TEST_F(PointMassSimTest, ResetWithBadTaskFailsAndKeepsEpisode) {
  auto s = sim_->reset(2, 5);
  ASSERT_TRUE(s);
  s = sim_->act(continuousAction(0, {0.f, 0.f}), s->header.stamp);
  ASSERT_TRUE(s);
  ASSERT_EQ(s->step, 1u);
  const Status before = *s;

  for (int task : {10, -1}) {
    const ssosil_msgs::Reset::Response res = sim_->callReset(task, 1);
    EXPECT_FALSE(res.success) << "task " << task;
    EXPECT_NE(res.message.find("unknown task " + std::to_string(task)), std::string::npos)
        << res.message;
    EXPECT_EQ(res.episode, before.episode);
    EXPECT_TRUE(res.task_name.empty());
  }
  // A rejected action makes the sim republish its status: the episode is as it was.
  const auto after = sim_->act(continuousAction(99, {0.f, 0.f}), before.header.stamp);
  ASSERT_NO_FATAL_FAILURE(expectRejected(after, before));
  EXPECT_EQ(after->seed, before.seed);
  EXPECT_EQ(after->task_name, before.task_name);
  EXPECT_EQ(after->header.stamp, before.header.stamp);
}

TEST_F(PointMassSimTest, ActionWithCurrentSeqAdvancesOneStep) {
  const auto s0 = sim_->reset(4, 11);
  ASSERT_TRUE(s0);
  const auto s1 = sim_->act(continuousAction(0, {0.5f, -0.25f}), s0->header.stamp);
  ASSERT_TRUE(s1);
  EXPECT_EQ(s1->step, 1u);
  EXPECT_EQ(s1->episode, s0->episode);
  EXPECT_EQ(s1->rejected_actions, s0->rejected_actions);
  EXPECT_EQ(s1->clamped_actions, s0->clamped_actions);
  EXPECT_GT(s1->header.stamp, s0->header.stamp);
  const auto image = sim_->images.waitForStamp(s1->header.stamp);
  ASSERT_TRUE(image) << "no image for step 1";
  EXPECT_EQ(image->data.size(), 64u * 64u * 3u);
  const auto state = sim_->states.waitForStamp(s1->header.stamp);
  ASSERT_TRUE(state);
  EXPECT_EQ(state->step, 1u);

  const auto s2 = sim_->act(continuousAction(1, {0.f, 0.f}), s1->header.stamp);
  ASSERT_TRUE(s2);
  EXPECT_EQ(s2->step, 2u);
}

TEST_F(PointMassSimTest, StaleSeqIsRejected) {
  const auto s0 = sim_->reset(1, 2);
  ASSERT_TRUE(s0);
  const auto s1 = sim_->act(continuousAction(0, {0.f, 0.f}), s0->header.stamp);
  ASSERT_TRUE(s1);
  ASSERT_EQ(s1->step, 1u);
  // The action for observation 0 again, then one for an observation not published yet.
  const auto s2 = sim_->act(continuousAction(0, {0.f, 0.f}), s0->header.stamp);
  ASSERT_NO_FATAL_FAILURE(expectRejected(s2, *s1));
  const auto s3 = sim_->act(continuousAction(5, {0.f, 0.f}), s1->header.stamp);
  ASSERT_NO_FATAL_FAILURE(expectRejected(s3, *s2));
}

TEST_F(PointMassSimTest, NanAndInfAreRejected) {
  auto s = sim_->reset(5, 3);
  ASSERT_TRUE(s);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (const std::vector<float>& values :
       std::vector<std::vector<float>>{{nan, 0.f}, {0.f, nan}, {inf, 0.f}, {0.f, -inf}}) {
    const Status before = *s;
    s = sim_->act(continuousAction(0, values), before.header.stamp);
    ASSERT_NO_FATAL_FAILURE(expectRejected(s, before));
  }
}

TEST_F(PointMassSimTest, WrongDimensionIsRejected) {
  auto s = sim_->reset(6, 4);
  ASSERT_TRUE(s);
  for (const std::vector<float>& values :
       std::vector<std::vector<float>>{{0.1f}, {0.1f, 0.2f, 0.3f}, {}}) {
    const Status before = *s;
    s = sim_->act(continuousAction(0, values), before.header.stamp);
    ASSERT_NO_FATAL_FAILURE(expectRejected(s, before));
  }
}

TEST_F(PointMassSimTest, DiscreteOrUnknownTypeIsRejected) {
  auto s = sim_->reset(7, 5);
  ASSERT_TRUE(s);
  Status before = *s;
  s = sim_->act(discreteAction(0, 1), before.header.stamp);
  ASSERT_NO_FATAL_FAILURE(expectRejected(s, before));

  before = *s;
  ssosil_msgs::Action unknown = continuousAction(0, {0.f, 0.f});
  unknown.type = 7;
  s = sim_->act(unknown, before.header.stamp);
  ASSERT_NO_FATAL_FAILURE(expectRejected(s, before));
}

TEST_F(PointMassSimTest, OutOfRangeIsClamped) {
  const auto s0 = sim_->reset(8, 6);
  ASSERT_TRUE(s0);
  const std::size_t n_applied = sim_->applied.size();
  const auto s1 = sim_->act(continuousAction(0, {5.f, -3.f}), s0->header.stamp);
  ASSERT_TRUE(s1);
  EXPECT_EQ(s1->step, 1u);
  EXPECT_EQ(s1->clamped_actions, s0->clamped_actions + 1);
  EXPECT_EQ(s1->rejected_actions, s0->rejected_actions);

  const auto applied = sim_->applied.waitForNext(n_applied);
  ASSERT_TRUE(applied) << "no action_applied";
  EXPECT_EQ(applied->type, ssosil_msgs::Action::TYPE_CONTINUOUS);
  EXPECT_EQ(applied->observation_seq, 0u);
  EXPECT_EQ(applied->header.stamp, s0->header.stamp);
  ASSERT_EQ(applied->continuous.size(), 2u);
  EXPECT_FLOAT_EQ(applied->continuous[0], 1.f);
  EXPECT_FLOAT_EQ(applied->continuous[1], -1.f);

  // An in-range action is applied as given.
  const auto s2 = sim_->act(continuousAction(1, {0.5f, -0.5f}), s1->header.stamp);
  ASSERT_TRUE(s2);
  EXPECT_EQ(s2->clamped_actions, s1->clamped_actions);
  const auto applied2 = sim_->applied.waitFor(
      n_applied, [](const ssosil_msgs::Action& a) { return a.observation_seq == 1; });
  ASSERT_TRUE(applied2);
  ASSERT_EQ(applied2->continuous.size(), 2u);
  EXPECT_FLOAT_EQ(applied2->continuous[0], 0.5f);
  EXPECT_FLOAT_EQ(applied2->continuous[1], -0.5f);
}

TEST_F(PointMassSimTest, EpisodeIsDoneAfterFiftyStepsThenRejects) {
  auto s = sim_->reset(9, 8);
  ASSERT_TRUE(s);
  const std::uint32_t rejected = s->rejected_actions;
  for (std::uint32_t k = 0; k < 50; ++k) {
    ASSERT_FALSE(s->done) << "done after " << k << " steps";
    s = sim_->act(continuousAction(k, {0.f, 0.f}), s->header.stamp);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->step, k + 1);
    ASSERT_EQ(s->rejected_actions, rejected);
  }
  EXPECT_TRUE(s->done);
  EXPECT_EQ(s->step, 50u);
  ASSERT_TRUE(sim_->images.waitForStamp(s->header.stamp)) << "no final image";

  const Status done = *s;
  s = sim_->act(continuousAction(50, {0.f, 0.f}), done.header.stamp);
  ASSERT_NO_FATAL_FAILURE(expectRejected(s, done));
  const Status after = *s;
  s = sim_->act(continuousAction(49, {0.f, 0.f}), done.header.stamp);
  ASSERT_NO_FATAL_FAILURE(expectRejected(s, after));
}

TEST_F(PointMassSimTest, ClockNeverGoesBack) {
  const std::size_t first = clock_->size();
  auto s = sim_->reset(0, 21);
  ASSERT_TRUE(s);
  for (std::uint32_t k = 0; k < 3; ++k) {
    s = sim_->act(continuousAction(k, {1.f, 0.f}), s->header.stamp);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->step, k + 1);
  }
  const ros::Time before_reset = s->header.stamp;
  s = sim_->reset(0, 21);  // the same episode again: time still moves on
  ASSERT_TRUE(s);
  EXPECT_GT(s->header.stamp, before_reset);
  for (std::uint32_t k = 0; k < 2; ++k) {
    s = sim_->act(continuousAction(k, {0.f, 1.f}), s->header.stamp);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->step, k + 1);
  }
  const ros::Time last = s->header.stamp;
  ASSERT_TRUE(clock_->waitFor(0, [&](const rosgraph_msgs::Clock& c) { return c.clock == last; }))
      << "no /clock at the last observation's stamp";

  // Every /clock since the node came up (resets of earlier tests included) strictly increases.
  const std::vector<rosgraph_msgs::Clock> clocks = clock_->all();
  ASSERT_GE(clocks.size(), first + 7);  // 2 resets + 5 steps in this test alone
  for (std::size_t i = 1; i < clocks.size(); ++i)
    EXPECT_GT(clocks[i].clock, clocks[i - 1].clock) << "at /clock message " << i;
  // The test node's own sim time follows the sim.
  EXPECT_TRUE(waitUntil([&] { return ros::Time::now() == last; }));
}

TEST_F(PointMassSimTest, TfMatchesState) {
  auto s = sim_->reset(2, 13);
  ASSERT_TRUE(s);
  std::vector<Status> observed{*s};
  for (std::uint32_t k = 0; k < 4; ++k) {
    s = sim_->act(continuousAction(k, {1.f, 1.f}), s->header.stamp);
    ASSERT_TRUE(s);
    observed.push_back(*s);
  }
  for (const Status& o : observed) {
    const ros::Time stamp = o.header.stamp;
    const auto state = sim_->states.waitForStamp(stamp);
    ASSERT_TRUE(state) << "no state at step " << o.step;
    ASSERT_TRUE(waitUntil([&] { return tf_buffer_->canTransform("world", "agent", stamp); }))
        << "no world->agent at step " << o.step;
    const geometry_msgs::TransformStamped t = tf_buffer_->lookupTransform("world", "agent", stamp);
    EXPECT_EQ(t.header.stamp, stamp);
    EXPECT_NEAR(t.transform.translation.x, state->agent_position.x, 1e-9);
    EXPECT_NEAR(t.transform.translation.y, state->agent_position.y, 1e-9);
    EXPECT_NEAR(t.transform.translation.z, 0.0, 1e-9);
    EXPECT_NEAR(t.transform.rotation.w, 1.0, 1e-9);
  }
  // The agent was pushed, so the checks above compared more than one position.
  const auto first = sim_->states.waitForStamp(observed.front().header.stamp);
  const auto last = sim_->states.waitForStamp(observed.back().header.stamp);
  ASSERT_TRUE(first && last);
  EXPECT_TRUE(first->agent_position.x != last->agent_position.x ||
              first->agent_position.y != last->agent_position.y);
}

// ---------------------------------------------------------------------------------------
// Pinpad (/pinpad)

class PinPadSimTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { sim_ = std::make_unique<SimClient>("/pinpad"); }
  static void TearDownTestSuite() { sim_.reset(); }
  void SetUp() override { ASSERT_TRUE(sim_->connect()) << "sim_node in /pinpad is not up"; }

  static std::unique_ptr<SimClient> sim_;
};

std::unique_ptr<SimClient> PinPadSimTest::sim_;

TEST_F(PinPadSimTest, ResetSucceeds) {
  const ssosil_msgs::Reset::Response res = sim_->callReset(0, 3);
  ASSERT_TRUE(res.success) << res.message;
  EXPECT_NE(res.task_name.find(" then "), std::string::npos) << res.task_name;
  const auto s = sim_->status.waitFor(
      0, [&](const Status& m) { return m.episode == res.episode && m.step == 0; });
  ASSERT_TRUE(s);
  EXPECT_EQ(s->env, "pinpad");
  EXPECT_EQ(s->task_id, 0);
  EXPECT_EQ(s->seed, 3u);
  EXPECT_EQ(s->max_steps, 60u);
  EXPECT_FALSE(s->done);
  const auto image = sim_->images.waitForStamp(s->header.stamp);
  ASSERT_TRUE(image);
  EXPECT_EQ(image->encoding, sensor_msgs::image_encodings::RGB8);
  EXPECT_EQ(image->data.size(), std::size_t{image->width} * image->height * 3);
  const auto info = sim_->camera_infos.waitForStamp(s->header.stamp);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->width, image->width);
  EXPECT_EQ(info->height, image->height);
  const auto state = sim_->states.waitForStamp(s->header.stamp);
  ASSERT_TRUE(state);
  EXPECT_EQ(state->object_positions.size(), 6u);
  EXPECT_TRUE(state->pads_pressed.empty());
}

TEST_F(PinPadSimTest, DiscreteActionSteps) {
  const auto s0 = sim_->reset(1, 4);
  ASSERT_TRUE(s0);
  const std::size_t n_applied = sim_->applied.size();
  const auto s1 = sim_->act(discreteAction(0, 0), s0->header.stamp);  // no-op: stays off pads
  ASSERT_TRUE(s1);
  EXPECT_EQ(s1->step, 1u);
  EXPECT_EQ(s1->rejected_actions, s0->rejected_actions);
  EXPECT_FALSE(s1->done);
  ASSERT_TRUE(sim_->images.waitForStamp(s1->header.stamp));
  const auto applied = sim_->applied.waitForNext(n_applied);
  ASSERT_TRUE(applied);
  EXPECT_EQ(applied->type, ssosil_msgs::Action::TYPE_DISCRETE);
  EXPECT_EQ(applied->discrete, 0);
  EXPECT_EQ(applied->observation_seq, 0u);
}

TEST_F(PinPadSimTest, ContinuousActionIsRejected) {
  const auto s0 = sim_->reset(2, 5);
  ASSERT_TRUE(s0);
  const auto s1 = sim_->act(continuousAction(0, {0.5f, 0.5f}), s0->header.stamp);
  ASSERT_NO_FATAL_FAILURE(expectRejected(s1, *s0));
}

TEST_F(PinPadSimTest, BadIndexIsRejected) {
  auto s = sim_->reset(3, 6);
  ASSERT_TRUE(s);
  for (int index : {7, 5, -1}) {
    const Status before = *s;
    s = sim_->act(discreteAction(0, index), before.header.stamp);
    ASSERT_NO_FATAL_FAILURE(expectRejected(s, before));
  }
}

TEST_F(PinPadSimTest, ResetWithTask30IsRefused) {
  auto s = sim_->reset(29, 7);  // the last valid task
  ASSERT_TRUE(s);
  const Status before = *s;
  const ssosil_msgs::Reset::Response res = sim_->callReset(30, 7);
  EXPECT_FALSE(res.success);
  EXPECT_NE(res.message.find("unknown task id 30"), std::string::npos) << res.message;
  EXPECT_EQ(res.episode, before.episode);
  s = sim_->act(discreteAction(5, 0), before.header.stamp);  // stale: republishes the status
  ASSERT_NO_FATAL_FAILURE(expectRejected(s, before));
  EXPECT_EQ(s->task_id, 29);
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  return ssosil_testing::runNodeTests(argc, argv, "test_sim_node");
}
