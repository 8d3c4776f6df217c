// The policy node's logic without ROS (PolicySession) against a scripted port and clock:
// each lockstep observation is answered once, a silent sim gets the action once more, demos
// and checkpoints wait for an episode's end, own episodes reset with consecutive seeds, and
// camera mode acts between start and stop with zero commands where it must.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/policy/policy_session.h"
#include "ssosil_learning/train/trainer.h"
#include "synthetic_data.h"

using namespace ssosil_learning;
namespace fs = std::filesystem;

namespace {

class ScriptedPort : public PolicySessionPort {
 public:
  double clock = 100.0;
  bool reset_ready = true;
  std::uint64_t next_episode = 1;
  std::vector<std::pair<SimObservation, PolicyAction>> actions;
  int resends = 0;
  std::vector<std::pair<int, std::uint32_t>> resets;  // task, seed
  std::vector<PolicySessionStatus> statuses;
  std::vector<std::string> logs;
  // Camera mode.
  std::vector<std::uint8_t> camera_rgb = std::vector<std::uint8_t>(16 * 16 * 3, 90);
  bool has_commands = false;
  bool command_ok = true;  // false: the action has no command (a zero went out instead)
  std::vector<std::uint32_t> commands, zeros;  // their seq

  double now() override { return clock; }
  void log(LogLevel, const std::string& text) override { logs.push_back(text); }
  void publishStatus(const PolicySessionStatus& s) override { statuses.push_back(s); }
  void sendAction(const SimObservation& o, const PolicyAction& a) override {
    actions.emplace_back(o, a);
  }
  void resendAction() override { ++resends; }
  bool resetReady(std::string* waiting_for) override {
    *waiting_for = "/sim/reset";
    return reset_ready;
  }
  ResetResult reset(int task, std::uint32_t seed) override {
    resets.emplace_back(task, seed);
    ResetResult r;
    r.ok = true;
    r.episode = next_episode++;
    r.task_name = "task" + std::to_string(task);
    return r;
  }
  CameraFrameView cameraFrame() override { return {camera_rgb.data(), 16, 16, clock}; }
  std::string subscribedCameraTopic() const override { return "/camera/image"; }
  void commandsFor(const PolicyRunner&) override { has_commands = true; }
  std::string commandText() const override { return "test commands"; }
  bool sendCommand(const PolicyAction&, std::uint32_t seq) override {
    (command_ok ? commands : zeros).push_back(seq);
    return command_ok;
  }
  bool sendZero(std::uint32_t seq) override {
    if (has_commands) zeros.push_back(seq);
    return has_commands;
  }
};

class PolicySessionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new test::TempDir();
    const std::string data = tmp_->file("pm");
    fs::create_directories(data);
    LabelSet labels;
    labels.env = "pointmass";
    for (int t = 0; t < 2; ++t)
      for (int d = 0; d < 2; ++d) {
        test::FixtureEpisode e;
        e.task_id = t;
        e.seed = static_cast<std::uint32_t>(10 * t + d);
        e.width = e.height = 16;
        e.steps = 6;
        const std::string name = "t" + std::to_string(t) + "_d" + std::to_string(d) + ".bag";
        test::writeDemoBag(data + "/" + name, e);
        labels.labelled.push_back({name, t});
      }
    for (int t = 2; t < 10; ++t) labels.held_out_tasks.push_back(t);
    labels.save(data + "/labels.yaml");
    ExperimentConfig c = testing_data::tinyConfig();
    c.env = "pointmass";
    c.steps = 5;
    c.dataset_dir = data;
    c.labels_file = data + "/labels.yaml";
    c.run_dir = tmp_->file("run");
    c.resume = false;
    c.optim.batch_size = 4;
    c.model.image_size = 8;
    c.model.conv_strides = {2, 1, 1, 1, 1};
    Trainer(c).run({});
  }
  static void TearDownTestSuite() {
    delete tmp_;
    tmp_ = nullptr;
  }

  static std::string bag(int task, int d) {
    return tmp_->file("pm/t" + std::to_string(task) + "_d" + std::to_string(d) + ".bag");
  }
  static PolicyNodeOptions options(bool conditioned = true) {
    PolicyNodeOptions o;
    o.checkpoint = tmp_->file("run");
    if (conditioned) o.demos = {bag(0, 0)};
    return o;
  }
  static SimObservation status(std::uint64_t episode, std::uint32_t step, bool done = false) {
    SimObservation s;
    s.episode = episode;
    s.step = step;
    s.done = done;
    s.env = "pointmass";
    s.task_id = 0;
    s.stamp_ns = 1000 * episode + step;
    return s;
  }
  static SimFrame frame(const SimObservation& s) {
    SimFrame f;
    f.stamp_ns = s.stamp_ns;
    f.encoding = "rgb8";
    f.width = f.height = 16;
    f.rgb.assign(16 * 16 * 3, static_cast<std::uint8_t>(s.step * 20));
    return f;
  }
  // One observation as the sim sends it: its status, then its image.
  static void observe(PolicySession& session, const SimObservation& s) {
    session.onSimStatus(s);
    session.onSimFrame(frame(s));
  }

  static test::TempDir* tmp_;
};

test::TempDir* PolicySessionTest::tmp_ = nullptr;

TEST_F(PolicySessionTest, AnswersEachObservationOnceAndOnlyWithItsOwnImage) {
  ScriptedPort port;
  PolicySession session(options(), port);
  observe(session, status(1, 0));
  ASSERT_EQ(port.actions.size(), 1u);
  EXPECT_EQ(port.actions[0].first.step, 0u);
  EXPECT_TRUE(port.actions[0].second.ok);
  // The same status again (a repeated message) is not answered twice.
  observe(session, status(1, 0));
  EXPECT_EQ(port.actions.size(), 1u);
  // A status whose image has not come yet waits for it; an image of another stamp is not it.
  session.onSimStatus(status(1, 1));
  SimFrame other = frame(status(1, 1));
  other.stamp_ns += 7;
  session.onSimFrame(other);
  EXPECT_EQ(port.actions.size(), 1u);
  session.onSimFrame(frame(status(1, 1)));
  ASSERT_EQ(port.actions.size(), 2u);
  EXPECT_EQ(port.actions[1].first.step, 1u);
  EXPECT_TRUE(session.episodeRunning());
  // A done status is never answered and ends the episode.
  observe(session, status(1, 2, true));
  EXPECT_EQ(port.actions.size(), 2u);
  EXPECT_FALSE(session.episodeRunning());
  EXPECT_EQ(session.status().actions, 2u);
  // An image that is not packed rgb8 (empty pixels) is not acted on, and says so.
  session.onSimStatus(status(2, 0));
  SimFrame bgr = frame(status(2, 0));
  bgr.encoding = "bgr8";
  bgr.rgb.clear();
  session.onSimFrame(bgr);
  EXPECT_EQ(port.actions.size(), 2u);
  EXPECT_NE(port.logs.back().find("not packed rgb8 (bgr8)"), std::string::npos) << port.logs.back();
  // Another env's sim is not answered.
  SimObservation pinpad = status(3, 0);
  pinpad.env = "pinpad";
  observe(session, pinpad);
  EXPECT_EQ(port.actions.size(), 2u);
}

TEST_F(PolicySessionTest, CountsUnansweredObservationsOnceEachWithoutADemo) {
  ScriptedPort port;
  PolicySession session(options(false), port);
  observe(session, status(1, 0));
  observe(session, status(1, 0));
  observe(session, status(1, 1));
  EXPECT_TRUE(port.actions.empty());
  EXPECT_EQ(session.status().observations_unanswered, 2u);
  // Conditioning answers the observation that waits.
  const DemoOutcome d = session.setDemos({bag(1, 0)});
  ASSERT_TRUE(d.success) << d.message;
  EXPECT_EQ(d.task_id, 1);
  ASSERT_EQ(port.actions.size(), 1u);
  EXPECT_EQ(port.actions[0].first.step, 1u);
}

TEST_F(PolicySessionTest, ASilentSimGetsTheActionOnceMore) {
  PolicyNodeOptions o = options();
  o.stuck_timeout = 2.0;
  ScriptedPort port;
  PolicySession session(o, port);
  observe(session, status(1, 0));
  port.clock += 1.0;
  session.tick();
  EXPECT_EQ(port.resends, 0);
  port.clock += 1.5;
  session.tick();
  session.tick();
  EXPECT_EQ(port.resends, 1);
  EXPECT_TRUE(session.status().sim_stuck);
  observe(session, status(1, 1));
  EXPECT_FALSE(session.status().sim_stuck);
  EXPECT_EQ(port.actions.size(), 2u);
}

TEST_F(PolicySessionTest, DemosAndCheckpointsWaitForTheEpisodesEnd) {
  ScriptedPort port;
  PolicySession session(options(), port);
  const std::vector<float> z0 = session.status().embedding;
  observe(session, status(1, 0));
  ASSERT_TRUE(session.episodeRunning());
  const DemoOutcome refused = session.setDemos({bag(1, 0)});
  EXPECT_FALSE(refused.success);
  EXPECT_NE(refused.message.find("an episode is running"), std::string::npos) << refused.message;
  const CheckpointOutcome ck = session.loadCheckpoint(tmp_->file("run"));
  EXPECT_FALSE(ck.success);
  EXPECT_TRUE(ck.conditioned);
  EXPECT_EQ(session.status().embedding, z0);
  // A played demo waits and takes effect when the episode is done.
  test::FixtureEpisode e;
  e.task_id = 1;
  e.seed = 11;
  e.width = e.height = 16;
  e.steps = 6;
  RecordedDemo demo;
  demo.env = "pointmass";
  demo.width = demo.height = 16;
  demo.num_frames = e.steps + 1;
  demo.frames = test::fixtureFrames(e);
  demo.task_id = 1;
  demo.source = "topic /demo";
  const std::string said = session.offerDemo(demo);
  EXPECT_NE(said.find("takes effect when episode 1 ends"), std::string::npos) << said;
  EXPECT_EQ(session.status().demo_pending, demo.source);
  EXPECT_EQ(session.status().demo_task_id, 0);
  observe(session, status(1, 1, true));
  EXPECT_EQ(session.status().demo_pending, "");
  EXPECT_EQ(session.status().demo_task_id, 1);
  EXPECT_NE(session.status().embedding, z0);
  // Between episodes both are taken; the new checkpoint keeps the conditioning.
  const CheckpointOutcome loaded = session.loadCheckpoint(tmp_->file("run"));
  EXPECT_TRUE(loaded.success) << loaded.message;
  EXPECT_TRUE(loaded.conditioned);
  EXPECT_EQ(session.setDemos({}).message, "set_demo: give bag_path or bag_paths");
  EXPECT_FALSE(session.loadCheckpoint(tmp_->file("missing")).success);
  EXPECT_TRUE(session.status().loaded);
}

TEST_F(PolicySessionTest, OwnEpisodesResetWithConsecutiveSeedsUntilDone) {
  PolicyNodeOptions o = options();
  o.episodes = 2;
  o.seed = 41;
  o.exit_when_done = true;
  ScriptedPort port;
  port.reset_ready = false;
  PolicySession session(o, port);
  session.tick();
  EXPECT_TRUE(port.resets.empty());
  EXPECT_NE(port.logs.back().find("waiting for /sim/reset"), std::string::npos);
  port.reset_ready = true;
  session.tick();
  ASSERT_EQ(port.resets.size(), 1u);
  EXPECT_EQ(port.resets[0], std::make_pair(0, 41u));  // the demo's task
  session.tick();  // the episode has not been seen yet: no second reset
  EXPECT_EQ(port.resets.size(), 1u);
  observe(session, status(1, 0));
  SimObservation end = status(1, 1, true);
  end.success = true;
  observe(session, end);
  session.tick();
  ASSERT_EQ(port.resets.size(), 2u);
  EXPECT_EQ(port.resets[1], std::make_pair(0, 42u));
  EXPECT_FALSE(session.finished());
  observe(session, status(2, 0));
  observe(session, status(2, 1, true));
  EXPECT_TRUE(session.finished());
  EXPECT_NE(port.logs.back().find("1 of 2 episodes succeeded"), std::string::npos);
  session.tick();
  EXPECT_EQ(port.resets.size(), 2u);
}

TEST_F(PolicySessionTest, CameraModeActsBetweenStartAndStopWithZeroCommands) {
  PolicyNodeOptions o = options(false);
  o.camera_topic = "/camera/image";
  o.frame_timeout = 0.5;
  ScriptedPort port;
  PolicySession session(o, port);
  port.has_commands = true;
  EXPECT_EQ(session.cameraTopic(), "/camera/image");
  const ServiceOutcome refused = session.start();
  EXPECT_FALSE(refused.success);
  EXPECT_NE(refused.message.find("not conditioned"), std::string::npos);
  ASSERT_TRUE(session.setDemos({bag(0, 0)}).success);
  session.onCameraFrame();
  session.driveCamera();  // not started: nothing
  EXPECT_TRUE(port.commands.empty());
  ASSERT_TRUE(session.start().success);
  EXPECT_TRUE(session.episodeRunning());
  session.driveCamera();
  ASSERT_EQ(port.commands.size(), 1u);
  session.driveCamera();  // the same frame is not acted on twice
  EXPECT_EQ(port.commands.size(), 1u);
  port.clock += 0.1;
  session.onCameraFrame();
  port.command_ok = false;
  session.driveCamera();
  EXPECT_EQ(port.commands.size(), 1u);
  EXPECT_EQ(session.status().zero_commands, 1u);
  EXPECT_NE(session.lastError().find("action without a command"), std::string::npos);
  // Frames stop: one zero command per outage.
  port.clock += 1.0;
  session.driveCamera();
  session.driveCamera();
  EXPECT_EQ(session.status().zero_commands, 2u);
  EXPECT_TRUE(session.status().frames_lost);
  // A refused frame is named once.
  session.onCameraRefused("encoding mono16");
  session.onCameraRefused("encoding mono16");
  EXPECT_EQ(session.lastError(), "encoding mono16");
  const ServiceOutcome stopped = session.stop();
  EXPECT_TRUE(stopped.success);
  EXPECT_NE(stopped.message.find("stopped after 2 actions"), std::string::npos) << stopped.message;
  EXPECT_FALSE(session.episodeRunning());
  EXPECT_EQ(session.status().zero_commands, 3u);
  session.stopRobot();
  EXPECT_EQ(session.status().zero_commands, 4u);
  EXPECT_EQ(session.status().mode, "camera");
}

}  // namespace
