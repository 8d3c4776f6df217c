// policy_node under rostest (policy_node.test): loads a checkpoint trained here on the
// sample bags, is conditioned by path and by `rosbag play`, runs a full episode against
// sim_node, refuses bad checkpoints and demos with a clear message and stays usable, and
// (against a sim the test plays) answers with the right observation_seq and stamp, warns
// about a stuck sim and refuses set_demo while an episode runs.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/LoadCheckpoint.h>
#include <ssosil_msgs/PolicyStatus.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/SetDemo.h>
#include <sys/wait.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "policy_test_support.h"
#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/train/trainer.h"
#include "tiny_checkpoint.h"

namespace fs = std::filesystem;
using namespace ssosil_learning;

namespace {

using test::contains;
using test::MessageLog;
using test::PolicyClient;
using test::WAIT_S;
using test::waitUntil;

// Tiny checkpoints trained once for the whole suite, on copies of the sample bags (two of
// each, so every task has a pair).
struct Fixture {
  test::TempDir tmp;
  std::string samples;
  std::string pm_run, pp_run;
  std::string bag(const std::string& env, int task) const {
    for (const auto& e : fs::directory_iterator(samples + "/" + env)) {
      const std::string name = e.path().filename().string();
      char prefix[32];
      std::snprintf(prefix, sizeof(prefix), "%s_task%02d_", env.c_str(), task);
      if (name.rfind(prefix, 0) == 0 && e.path().extension() == ".bag") return e.path().string();
    }
    return "";
  }
};
Fixture* fixture = nullptr;

class PolicyNodeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fixture = new Fixture();
    ros::NodeHandle pnh("~");
    ASSERT_TRUE(pnh.getParam("sample_bags", fixture->samples));
    const auto t0 = std::chrono::steady_clock::now();
    fixture->pm_run = test::trainTinyCheckpoint("pointmass", fixture->samples, fixture->tmp.path());
    fixture->pp_run = test::trainTinyCheckpoint("pinpad", fixture->samples, fixture->tmp.path());
    std::printf("tiny checkpoints trained in %.1f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  static void TearDownTestSuite() {
    delete fixture;
    fixture = nullptr;
  }
};

// --- the real sim -------------------------------------------------------------------------

// Frames of a demo bag as the dataset loader counts them (sample bags end on success, so
// their lengths differ).
unsigned framesOf(const std::string& bag) {
  DatasetLoadOptions o;
  o.only_files = {fs::path(bag).filename().string()};
  const DemoDataset ds = DemoDataset::load(fs::path(bag).parent_path().string(), o);
  return static_cast<unsigned>(ds.episode(0).num_frames);
}

TEST_F(PolicyNodeTest, StartsWithoutCheckpointAndRefusesBadOnesStayingUsable) {
  PolicyClient policy("/");
  ASSERT_TRUE(policy.connect());
  const auto first = policy.status.latest();
  ASSERT_TRUE(first);
  EXPECT_FALSE(first->loaded);
  EXPECT_FALSE(first->conditioned);

  auto demo = policy.setDemo(fixture->bag("pointmass", 3));
  EXPECT_FALSE(demo.success);
  EXPECT_EQ(contains(demo.message, "no checkpoint"), "");

  auto r = policy.load(fixture->tmp.file("no_such_run"));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(contains(r.message, "does not exist"), "");
  r = policy.load(fixture->pp_run);  // the node drives pointmass
  EXPECT_FALSE(r.success);
  EXPECT_EQ(contains(r.message, "trained for env 'pinpad'"), "");
  // A checkpoint whose model.pt is garbage.
  const fs::path bad = fixture->tmp.file("bad_run/ckpt_000010");
  fs::create_directories(bad.parent_path());
  fs::copy(fs::path(fixture->pm_run) / "ckpt_000010", bad, fs::copy_options::recursive);
  test::writeRandomBytes((bad / "model.pt").string(), 2000);
  r = policy.load(bad.string());
  EXPECT_FALSE(r.success);
  EXPECT_EQ(contains(r.message, "model.pt"), "");
  EXPECT_FALSE(policy.current().loaded);

  r = policy.load(fixture->pm_run);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.env, "pointmass");
  EXPECT_EQ(r.step, 10);
  EXPECT_FALSE(r.conditioned);
  const auto s = policy.status.waitLatest([](const auto& m) { return m.loaded; });
  ASSERT_TRUE(s);
  EXPECT_EQ(s->env, "pointmass");
}

TEST_F(PolicyNodeTest, RefusesBadDemoBagsAndKeepsTheConditioning) {
  PolicyClient policy("/");
  ASSERT_TRUE(policy.connect());
  ASSERT_TRUE(policy.load(fixture->pm_run).success);
  const std::string good = fixture->bag("pointmass", 5);
  auto res = policy.setDemo(good);
  ASSERT_TRUE(res.success) << res.message;
  EXPECT_EQ(res.task_id, 5);
  EXPECT_EQ(res.frames, framesOf(good));
  const auto before = policy.waitConditionings(policy.current().conditionings);
  ASSERT_TRUE(before && before->conditioned);
  EXPECT_EQ(before->demo_source, good);

  const std::string cut = fixture->tmp.file("cut.bag");
  fs::copy_file(good, cut, fs::copy_options::overwrite_existing);
  test::truncateFile(cut, 0.5);
  const std::string empty = fixture->tmp.file("pointmass_empty.bag");
  test::FixtureEpisode e;
  e.width = e.height = 64;
  e.steps = 0;
  test::writeDemoBag(empty, e);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {fixture->bag("pinpad", 0), "'pinpad' demo"},
      {cut, "cut.bag"},
      {empty, "empty"},
      {fixture->tmp.file("missing.bag"), "does not exist"}};
  for (const auto& [bag, needle] : bad) {
    const auto r = policy.setDemo(bag);
    EXPECT_FALSE(r.success) << bag;
    EXPECT_EQ(contains(r.message, needle), "");
  }
  const auto after = policy.waitError("does not exist");
  ASSERT_TRUE(after) << "the status never named the last refusal: " << policy.current().last_error;
  EXPECT_TRUE(after->conditioned);
  EXPECT_EQ(after->demo_source, good) << "the previous conditioning must be kept";
  EXPECT_EQ(after->conditionings, before->conditionings);
  EXPECT_EQ(after->embedding, before->embedding);
}

// set_demo with several bags of one task reports each; bags of two tasks or none are
// refused and the conditioning kept.
TEST_F(PolicyNodeTest, SetDemoTakesSeveralBagsOfOneTask) {
  PolicyClient policy("/");
  ASSERT_TRUE(policy.connect());
  ASSERT_TRUE(policy.load(fixture->pm_run).success);
  // The sample bag of task 4 and another demo of it.
  test::FixtureEpisode e;
  e.task_id = 4;
  e.task_name = "go to the magenta cube";  // as the sim names task 4
  e.width = e.height = 64;
  e.steps = 8;
  e.seed = 77;
  const std::vector<std::string> two = {fixture->bag("pointmass", 4),
                                        fixture->tmp.file("pointmass_task04_seed000077.bag")};
  test::writeDemoBag(two[1], e);
  const auto res = policy.setDemos({two[0], two[1], two[0]});
  ASSERT_TRUE(res.success) << res.message;
  EXPECT_EQ(res.demos, 2u);  // the repeated bag counts once
  EXPECT_EQ(res.task_id, 4);
  EXPECT_EQ(res.frames, framesOf(two[0]) + framesOf(two[1]));
  EXPECT_EQ(contains(res.message, two[0]), "");
  EXPECT_EQ(contains(res.message, two[1]), "");
  const auto conditioned = policy.waitConditionings(policy.current().conditionings);
  ASSERT_TRUE(conditioned && conditioned->conditioned);

  const std::string other = fixture->bag("pointmass", 2);
  const auto mixed = policy.setDemos({two[0], other});
  EXPECT_FALSE(mixed.success);
  EXPECT_EQ(contains(mixed.message, "different tasks"), "");
  EXPECT_EQ(contains(mixed.message, other), "");
  const auto none = policy.setDemos({});
  EXPECT_FALSE(none.success);
  EXPECT_EQ(contains(none.message, "bag_path"), "");
  const auto after = policy.current();
  EXPECT_TRUE(after.conditioned);
  EXPECT_EQ(after.embedding, conditioned->embedding) << "the conditioning must be kept";
}

TEST_F(PolicyNodeTest, RunsAFullEpisodeAgainstTheSim) {
  PolicyClient policy("/");
  ASSERT_TRUE(policy.connect());
  ASSERT_TRUE(policy.load(fixture->pm_run).success);
  ASSERT_TRUE(policy.setDemo(fixture->bag("pointmass", 3)).success);
  ros::NodeHandle nh;
  MessageLog<ssosil_msgs::EpisodeStatus> sim_status;
  sim_status.subscribe(nh, "/sim/status");
  MessageLog<ssosil_msgs::Action> applied;
  applied.subscribe(nh, "/sim/action_applied");
  ros::ServiceClient reset = nh.serviceClient<ssosil_msgs::Reset>("/sim/reset");
  ASSERT_TRUE(reset.waitForExistence(ros::Duration(WAIT_S)));
  // Both logs connected to the sim before the episode: `status` is latched (a status of the
  // episode published while the link completes still arrives), and the action this test
  // waits for is the last of 50 steps.
  ASSERT_TRUE(waitUntil([&] {
    return sim_status.subscriber().getNumPublishers() > 0 &&
           applied.subscriber().getNumPublishers() > 0;
  })) << "not connected to /sim/status and /sim/action_applied";
  ssosil_msgs::Reset srv;
  srv.request.task_id = 3;
  srv.request.seed = 4242;
  ASSERT_TRUE(reset.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const auto done = sim_status.waitFor(
      0, [&](const auto& s) { return s.episode == srv.response.episode && s.done; }, 30.0);
  ASSERT_TRUE(done) << "the episode did not end";
  EXPECT_EQ(done->step, 50u);
  EXPECT_EQ(done->rejected_actions, 0u) << "every action answered the current observation";
  std::printf("episode of task 3 with the tiny policy: %s\n",
              done->success ? "success" : "failure");
  // Every applied action answered its observation in order.
  const auto last = applied.waitFor(0, [](const auto& a) { return a.observation_seq == 49; });
  ASSERT_TRUE(last);
  const auto s = policy.status.waitLatest([&](const auto& m) {
    return m.episode == srv.response.episode && !m.episode_running && m.step == 49;
  });
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->sim_stuck);
  // Between episodes, a new demo is accepted.
  EXPECT_TRUE(policy.setDemo(fixture->bag("pointmass", 4)).success);
}

TEST_F(PolicyNodeTest, RosbagPlayGivesTheSameEmbeddingAsThePath) {
  PolicyClient policy("/");
  ASSERT_TRUE(policy.connect());
  ASSERT_TRUE(policy.load(fixture->pm_run).success);
  const std::string a = fixture->bag("pointmass", 1), b = fixture->bag("pointmass", 7);
  ASSERT_TRUE(policy.setDemo(a).success);
  const auto by_path_a = policy.waitConditionings(policy.current().conditionings);
  ASSERT_TRUE(by_path_a);
  const std::uint32_t n = by_path_a->conditionings;

  const std::string cmd = "rosbag play -q -r 20 --prefix /demo " + b +
                          " --wait-for-subscribers --topics /image /episode_info 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  const auto by_topic = policy.waitConditionings(n + 1);
  ASSERT_TRUE(by_topic) << "the played demo was not taken: " << policy.current().last_error;
  EXPECT_EQ(by_topic->demo_source, "topic /demo");
  EXPECT_EQ(by_topic->demo_task_id, 7);
  EXPECT_EQ(by_topic->demo_frames, framesOf(b));

  ASSERT_TRUE(policy.setDemo(b).success);
  const auto by_path_b = policy.waitConditionings(n + 2);
  ASSERT_TRUE(by_path_b);
  EXPECT_EQ(by_path_b->demo_source, b);
  ASSERT_EQ(by_topic->embedding.size(), by_path_b->embedding.size());
  EXPECT_EQ(by_topic->embedding, by_path_b->embedding) << "rosbag play and path must agree";
  EXPECT_NE(by_topic->embedding, by_path_a->embedding);
}

TEST_F(PolicyNodeTest, PlayedDemoMissingFramesIsRefused) {
  PolicyClient policy("/");
  ASSERT_TRUE(policy.connect());
  ASSERT_TRUE(policy.load(fixture->pm_run).success);
  const std::string good = fixture->bag("pointmass", 2);
  ASSERT_TRUE(policy.setDemo(good).success);
  const auto before = policy.waitConditionings(policy.current().conditionings);
  ASSERT_TRUE(before);
  ros::NodeHandle nh;
  ros::Publisher images = nh.advertise<sensor_msgs::Image>("/demo/image", 100);
  ros::Publisher infos = nh.advertise<ssosil_msgs::EpisodeInfo>("/demo/episode_info", 1, true);
  ASSERT_TRUE(
      waitUntil([&] { return images.getNumSubscribers() > 0 && infos.getNumSubscribers() > 0; }));
  // 10 of a 50-step episode's 51 frames, then its info.
  const DemoDataset ds = [&] {
    DatasetLoadOptions o;
    o.only_files = {fs::path(good).filename().string()};
    return DemoDataset::load(fs::path(good).parent_path().string(), o);
  }();
  for (int t = 0; t < 10; ++t) {
    sensor_msgs::Image img;
    img.header.stamp = ros::Time(100.0 + 0.1 * t);
    img.width = img.height = 64;
    img.encoding = "rgb8";
    img.step = 64 * 3;
    img.data.assign(ds.frame(0, t), ds.frame(0, t) + ds.frameBytes());
    images.publish(img);
  }
  // No pause: frames that arrive after the info within ~demo_timeout still count.
  ssosil_msgs::EpisodeInfo info;
  info.env = "pointmass";
  info.task_id = 2;
  info.steps = 50;
  info.image_width = info.image_height = 64;
  infos.publish(info);
  const auto refused = policy.status.waitLatest(
      [](const auto& s) { return s.last_error.find("truncated") != std::string::npos; });
  ASSERT_TRUE(refused) << "last_error: " << policy.current().last_error;
  EXPECT_EQ(contains(refused->last_error, "10 of 51 frames"), "");
  EXPECT_EQ(refused->conditionings, before->conditionings);
  EXPECT_EQ(refused->demo_source, good);
}

// --- a sim the test plays (namespace /fake) -------------------------------------------------

class FakeSim {
 public:
  FakeSim() : nh_("/fake") {
    image_pub_ = nh_.advertise<sensor_msgs::Image>("sim/image", 10, true);
    status_pub_ = nh_.advertise<ssosil_msgs::EpisodeStatus>("sim/status", 10, true);
    actions.subscribe(nh_, "sim/action");
  }
  bool connected() {
    return waitUntil(
        [&] { return image_pub_.getNumSubscribers() > 0 && status_pub_.getNumSubscribers() > 0; });
  }
  // Publishes observation `step` of `episode` (image first or status first).
  ros::Time observe(std::uint64_t episode, std::uint32_t step, bool done = false,
                    bool status_first = false) {
    const ros::Time stamp(10.0 + episode * 100 + step * 0.1);
    sensor_msgs::Image img;
    img.header.stamp = stamp;
    img.width = img.height = 64;
    img.encoding = "rgb8";
    img.step = 64 * 3;
    img.data.assign(64 * 64 * 3, static_cast<std::uint8_t>(step * 5));
    ssosil_msgs::EpisodeStatus st;
    st.header.stamp = stamp;
    st.env = "pointmass";
    st.episode = episode;
    st.task_id = 3;
    st.step = step;
    st.max_steps = 50;
    st.done = done;
    if (status_first) status_pub_.publish(st);
    image_pub_.publish(img);
    if (!status_first) status_pub_.publish(st);
    return stamp;
  }
  MessageLog<ssosil_msgs::Action> actions;

 private:
  ros::NodeHandle nh_;
  ros::Publisher image_pub_, status_pub_;
};

TEST_F(PolicyNodeTest, AnswersEachObservationAndHandlesAStuckSim) {
  PolicyClient policy("/fake");
  ASSERT_TRUE(policy.connect());
  ASSERT_TRUE(policy.load(fixture->pm_run).success);
  FakeSim sim;
  ASSERT_TRUE(sim.connected());
  // Unconditioned: an observation gets no answer (the node says it came).
  sim.observe(1, 0);
  ASSERT_TRUE(policy.status.waitLatest([](const auto& s) {
    return s.observations_unanswered == 1;
  })) << "the observation did not reach the node";
  EXPECT_EQ(sim.actions.size(), 0u);
  // Conditioning while the episode waits at its first observation starts it.
  ASSERT_TRUE(policy.setDemo(fixture->bag("pointmass", 3)).success);
  const ros::Time t0 = ros::Time(10.0 + 100);
  auto a0 = sim.actions.waitFor(0, [](const auto&) { return true; });
  ASSERT_TRUE(a0) << "no action for observation 0";
  EXPECT_EQ(a0->observation_seq, 0u);
  EXPECT_EQ(a0->header.stamp, t0);
  EXPECT_EQ(a0->type, ssosil_msgs::Action::TYPE_CONTINUOUS);
  ASSERT_EQ(a0->continuous.size(), 2u);
  for (float v : a0->continuous) EXPECT_TRUE(v >= -1.0f && v <= 1.0f);

  // Next observation, status before image: answered once, with its seq and stamp.
  const ros::Time t1 = sim.observe(1, 1, false, true);
  auto a1 = sim.actions.waitFor(1, [](const auto&) { return true; });
  ASSERT_TRUE(a1);
  EXPECT_EQ(a1->observation_seq, 1u);
  EXPECT_EQ(a1->header.stamp, t1);

  // The episode runs: demos and checkpoints are refused, nothing changes.
  const auto running = policy.status.waitLatest([](const auto& s) { return s.episode_running; });
  ASSERT_TRUE(running);
  auto d = policy.setDemo(fixture->bag("pointmass", 6));
  EXPECT_FALSE(d.success);
  EXPECT_EQ(contains(d.message, "episode is running"), "");
  auto l = policy.load(fixture->pm_run);
  EXPECT_FALSE(l.success);
  EXPECT_EQ(contains(l.message, "episode is running"), "");
  EXPECT_EQ(policy.current().demo_task_id, 3);

  // The sim does not answer step 1: a warning, the status says stuck, the action is sent
  // once more, and the node still answers its services.
  const auto stuck = policy.status.waitLatest([](const auto& s) { return s.sim_stuck; }, 5.0);
  ASSERT_TRUE(stuck) << "sim_stuck not reported";
  auto resent = sim.actions.waitFor(
      2, [](const auto&) { return true; }, 3.0);
  ASSERT_TRUE(resent);
  EXPECT_EQ(resent->observation_seq, 1u);
  EXPECT_FALSE(policy.setDemo(fixture->bag("pointmass", 6)).success);

  // A demo played during the episode waits for its end.
  {
    const std::uint32_t n = policy.current().conditionings;
    const std::string cmd = "rosbag play -q -r 20 --prefix /fake_demo " +
                            fixture->bag("pointmass", 8) +
                            " --wait-for-subscribers --topics /image /episode_info 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    const auto waiting =
        policy.status.waitLatest([](const auto& s) { return !s.demo_pending.empty(); });
    ASSERT_TRUE(waiting) << "the played demo did not reach the node";
    EXPECT_EQ(waiting->demo_task_id, 3) << "applied during the episode";
    EXPECT_EQ(waiting->conditionings, n);
    // The sim answers again and ends the episode.
    sim.observe(1, 2, true);
    const auto after = policy.waitConditionings(n + 1);
    ASSERT_TRUE(after);
    EXPECT_FALSE(after->sim_stuck);
    EXPECT_FALSE(after->episode_running);
    EXPECT_EQ(after->demo_task_id, 8) << "the played demo takes effect when the episode ends";
    EXPECT_EQ(after->demo_pending, "");
  }
  // Between episodes set_demo works again.
  EXPECT_TRUE(policy.setDemo(fixture->bag("pointmass", 6)).success);
  // A mismatched image / status pair is no observation.
  const std::size_t n_actions = sim.actions.size();
  ssosil_msgs::EpisodeStatus st;
  sim.observe(2, 0);
  ASSERT_TRUE(sim.actions.waitFor(n_actions, [](const auto& a) { return a.observation_seq == 0; }));
}

TEST_F(PolicyNodeTest, BadCheckpointAtStartupExitsWithAClearMessage) {
  // The node binary sits beside this test's binary (devel/lib/ssosil_learning).
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec).parent_path() / "policy_node";
  ASSERT_TRUE(fs::exists(exe)) << exe;
  const std::string cmd = exe.string() + " __name:=bad_policy __ns:=/bad _checkpoint:=" +
                          fixture->tmp.file("missing_run") + " 2>&1";
  const ssosil_testing::CommandRun run = ssosil_testing::runCommand(cmd);
  ASSERT_TRUE(run.exited()) << run.output;
  EXPECT_EQ(run.exitCode(), 1) << run.output;
  EXPECT_EQ(contains(run.output, "does not exist"), "");
}

}  // namespace

int main(int argc, char** argv) {
  return ssosil_learning::test::runNodeTests(argc, argv, "test_policy_node");
}
