// The sim node's logic without ROS (SimSession) on a scripted env and port: lockstep applies
// only the action for the current observation, and counts what it rejects or clamps; resets
// by id or name; free running applies the latest action at each tick; simulated time only
// moves forward, across resets too.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ssosil_sim/errors.h"
#include "ssosil_sim/sim_session.h"

using namespace ssosil_sim;

namespace {

// Two tasks, three steps, continuous 2-d actions in [-1, 1]; NaN is rejected.
class ScriptedEnv : public Env {
 public:
  std::vector<Action> stepped;
  std::string name() const override { return "scripted"; }
  int numTasks() const override { return 2; }
  std::string taskName(int t) const override {
    if (t < 0 || t >= 2) throw UnknownTaskError("task " + std::to_string(t) + " of 2");
    return t == 0 ? "left" : "right";
  }
  ActionType actionType() const override { return ActionType::Continuous; }
  int actionDim() const override { return 2; }
  int maxSteps() const override { return 3; }
  int imageWidth() const override { return 2; }
  int imageHeight() const override { return 2; }
  double stepSeconds() const override { return 0.05; }
  void reset(int task, std::uint32_t seed) override {
    taskName(task);
    state_ = EnvState();
    state_.task_id = task;
    state_.seed = seed;
  }
  ActionCheck step(const Action& a) override {
    if (a.continuous.size() != 2 || std::isnan(a.continuous[0]) || std::isnan(a.continuous[1]))
      return ActionCheck::Rejected;
    stepped.push_back(a);
    ++state_.step;
    state_.done = state_.step == 3;
    state_.success = state_.done && state_.task_id == 1;
    return std::abs(a.continuous[0]) > 1 || std::abs(a.continuous[1]) > 1 ? ActionCheck::Clamped
                                                                          : ActionCheck::Applied;
  }
  const Image& image() override { return image_; }
  EnvState state() const override { return state_; }

 private:
  EnvState state_;
  Image image_{2, 2, std::vector<std::uint8_t>(12, 1)};
};

class ScriptedPort : public SimPort {
 public:
  std::vector<SimStatus> observations, statuses;
  std::vector<std::pair<Action, std::uint32_t>> applied;
  std::vector<std::uint64_t> applied_stamps, clocks;
  std::vector<std::string> warnings;
  std::uint64_t wall = 5000000000;
  void publishObservation(Env&, const SimStatus& s) override { observations.push_back(s); }
  void publishApplied(const Action& a, std::uint32_t step, std::uint64_t stamp) override {
    applied.emplace_back(a, step);
    applied_stamps.push_back(stamp);
  }
  void publishStatus(const SimStatus& s) override { statuses.push_back(s); }
  void publishClock(std::uint64_t ns) override { clocks.push_back(ns); }
  std::uint64_t wallNowNs() override { return wall += 7; }
  void warnThrottled(const std::string& t) override { warnings.push_back(t); }
};

struct Rig {
  ScriptedPort port;
  ScriptedEnv* env;
  std::unique_ptr<SimSession> session;
  Rig(bool lockstep, bool use_sim_time) {
    auto e = std::make_unique<ScriptedEnv>();
    env = e.get();
    session = std::make_unique<SimSession>(std::move(e), lockstep, use_sim_time, port);
    session->start();
  }
  void act(float x, std::uint32_t seq) {
    session->onAction(Action::makeContinuous(x, 0.f), "", seq, 42);
  }
};

TEST(SimSession, LockstepAppliesOnlyTheActionForTheCurrentObservation) {
  Rig rig(true, false);
  rig.act(0.5f, 0);  // before any reset
  EXPECT_TRUE(rig.port.applied.empty());
  EXPECT_TRUE(rig.port.statuses.empty());  // no episode: no status
  ASSERT_FALSE(rig.port.warnings.empty());
  EXPECT_NE(rig.port.warnings.back().find("no episode running"), std::string::npos);

  const ResetOutcome bad = rig.session->reset(0, "up", 3);
  EXPECT_FALSE(bad.success);
  EXPECT_NE(bad.message.find("unknown task 'up'"), std::string::npos) << bad.message;
  EXPECT_FALSE(rig.session->reset(5, "", 3).success);
  const ResetOutcome r = rig.session->reset(0, "right", 3);  // the name wins over the id
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.episode, 1u);
  EXPECT_EQ(r.task_name, "right");
  ASSERT_EQ(rig.port.observations.size(), 1u);
  const SimStatus first = rig.port.observations[0];
  EXPECT_EQ(first.task_id, 1);
  EXPECT_EQ(first.seed, 3u);
  EXPECT_EQ(first.stamp_ns, 1050000000u);  // simulated time: 1 s + one step

  rig.act(0.5f, 0);
  ASSERT_EQ(rig.port.applied.size(), 1u);
  EXPECT_EQ(rig.port.applied[0].second, 0u);
  EXPECT_EQ(rig.port.applied_stamps[0], 42u);  // the answered observation's stamp
  EXPECT_EQ(rig.port.observations.back().step, 1u);
  // The same observation answered again: stale, rejected, the status says so.
  rig.act(0.5f, 0);
  EXPECT_EQ(rig.port.applied.size(), 1u);
  ASSERT_EQ(rig.port.statuses.size(), 1u);
  EXPECT_EQ(rig.port.statuses[0].rejected_actions, 2u);
  EXPECT_NE(rig.port.warnings.back().find("stale action for observation 0, current is 1"),
            std::string::npos);
  // Unreadable and invalid actions are rejected with their reason.
  rig.session->onAction(std::nullopt, "unknown type 7", 1, 42);
  EXPECT_NE(rig.port.warnings.back().find("unknown type 7"), std::string::npos);
  rig.session->onAction(Action::makeContinuous(NAN, 0.f), "", 1, 42);
  EXPECT_NE(rig.port.warnings.back().find("invalid action for scripted"), std::string::npos);
  // Out of range: applied, clamped in what is reported.
  rig.act(3.0f, 1);
  ASSERT_EQ(rig.port.applied.size(), 2u);
  EXPECT_EQ(rig.port.applied[1].first.continuous[0], 1.0f);
  EXPECT_EQ(rig.env->stepped.back().continuous[0], 3.0f);  // the env clamps itself
  EXPECT_EQ(rig.session->status().clamped_actions, 1u);
  EXPECT_EQ(rig.session->status().rejected_actions, 4u);
  rig.act(0.1f, 2);
  EXPECT_TRUE(rig.session->status().done);
  EXPECT_TRUE(rig.session->status().success);
  rig.act(0.1f, 3);  // after the end
  EXPECT_EQ(rig.port.applied.size(), 3u);
  EXPECT_NE(rig.port.warnings.back().find("no episode running"), std::string::npos);

  // Simulated time keeps going across a reset.
  const std::uint64_t before = rig.port.observations.back().stamp_ns;
  ASSERT_TRUE(rig.session->reset(0, "", 4).success);
  EXPECT_EQ(rig.port.observations.back().stamp_ns, before + 50000000u);
  EXPECT_EQ(rig.port.observations.back().episode, 2u);
  EXPECT_EQ(rig.port.observations.back().task_name, "left");
  EXPECT_TRUE(rig.port.clocks.empty());  // no /use_sim_time
}

TEST(SimSession, FreeRunningAppliesTheLatestActionAtEachTick) {
  Rig rig(false, false);
  rig.session->tick();  // no episode yet
  EXPECT_TRUE(rig.port.applied.empty());
  ASSERT_TRUE(rig.session->reset(1, "", 0).success);
  EXPECT_EQ(rig.port.observations.back().stamp_ns, 5000000007u);  // wall clock
  rig.session->tick();                                            // no action yet: zero
  ASSERT_EQ(rig.port.applied.size(), 1u);
  EXPECT_EQ(rig.port.applied[0].first.continuous, (std::vector<float>{0.f, 0.f}));
  rig.act(0.7f, 99);  // any observation: kept for the next tick
  EXPECT_EQ(rig.port.applied.size(), 1u);
  rig.session->tick();
  rig.session->tick();
  ASSERT_EQ(rig.port.applied.size(), 3u);
  EXPECT_EQ(rig.port.applied[2].first.continuous[0], 0.7f);
  rig.session->tick();  // done after three steps
  EXPECT_EQ(rig.port.applied.size(), 3u);
}

TEST(SimSession, WithSimTimeTheClockMovesWithEveryObservation) {
  Rig rig(false, true);
  ASSERT_EQ(rig.port.clocks, (std::vector<std::uint64_t>{1000000000u}));
  ASSERT_TRUE(rig.session->reset(0, "", 0).success);
  rig.session->tick();
  EXPECT_EQ(rig.port.clocks, (std::vector<std::uint64_t>{1000000000u, 1050000000u, 1100000000u}));
  EXPECT_EQ(rig.port.observations.back().stamp_ns, 1100000000u);  // sim time, not the wall
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
