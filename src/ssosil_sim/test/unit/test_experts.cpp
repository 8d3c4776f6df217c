// Unit tests of the scripted experts. Each env has its own self-contained section below
// ("// ---- <env> ----"); append new sections at the end of the file.

#include <gtest/gtest.h>

// catkin_add_gtest links GTest::gtest without gtest_main, so the file brings one main for
// all sections. Do not add another.
int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// ---- pinpad ----

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "experts/pin_pad_expert.h"
#include "ssosil_sim/env_config.h"
#include "ssosil_sim/expert.h"
#include "ssosil_sim/pin_pad_env.h"
#include "ssosil_sim/pin_pad_layout.h"

namespace ssosil_sim {
namespace {

EnvConfig pinPadExpertConfig() {
  EnvConfig config;
  config.env = "pinpad";
  return config;
}

struct PinPadRun {
  EnvState final_state;
  std::vector<int> actions;
};

PinPadRun runPinPadEpisode(PinPadEnv& env, Expert& expert, int task, std::uint32_t seed) {
  env.reset(task, seed);
  expert.reset(seed);
  PinPadRun run;
  while (!env.done()) {
    const Action action = expert.act(env.state());
    run.actions.push_back(action.discrete);
    if (env.step(action) != ActionCheck::Applied) {
      ADD_FAILURE() << "expert action rejected";
      break;
    }
  }
  run.final_state = env.state();
  return run;
}

TEST(PinPadExpert, SucceedsOnSeededEpisodesOfAllTasks) {
  PinPadEnv env(pinPadExpertConfig());
  auto expert = makePinPadExpert();
  int episodes = 0;
  int successes = 0;
  int longest = 0;
  for (std::uint32_t seed = 0; seed < 20; ++seed) {
    for (int task = 0; task < pin_pad::NUM_TASKS; ++task) {
      const PinPadRun run = runPinPadEpisode(env, *expert, task, 1000 * seed + task);
      ++episodes;
      if (run.final_state.success) ++successes;
      // It never touches a pad other than the task's two.
      EXPECT_EQ(run.final_state.pads_pressed,
                (std::vector<int>{pin_pad::taskFirstPad(task), pin_pad::taskSecondPad(task)}));
      longest = std::max(longest, run.final_state.step);
    }
  }
  EXPECT_EQ(episodes, 600);
  EXPECT_GE(successes, 0.99 * episodes);
  EXPECT_EQ(successes, episodes);  // shortest paths always fit the default 60-step limit
  RecordProperty("longest_episode", longest);
}

TEST(PinPadExpert, FitsTheStepLimitFromEveryStartCell) {
  // The start does not depend on the task, so one seed per start cell covers every start.
  PinPadEnv env(pinPadExpertConfig());
  std::map<std::pair<int, int>, std::uint32_t> seed_of_start;
  for (std::uint32_t seed = 0; seed < 20000 && seed_of_start.size() < 108; ++seed) {
    env.reset(0, seed);
    const EnvState s = env.state();
    seed_of_start.emplace(
        std::make_pair(static_cast<int>(s.agent_position.y), static_cast<int>(s.agent_position.x)),
        seed);
  }
  ASSERT_EQ(seed_of_start.size(), 108u);  // every free floor cell
  PinPadExpert expert;
  int longest = 0;
  for (int task = 0; task < pin_pad::NUM_TASKS; ++task) {
    for (const auto& entry : seed_of_start) {
      const PinPadRun run = runPinPadEpisode(env, expert, task, entry.second);
      ASSERT_TRUE(run.final_state.success) << "task " << task << " start (" << entry.first.first
                                           << ", " << entry.first.second << ")";
      longest = std::max(longest, run.final_state.step);
    }
  }
  // Comfortable margin under the default limit of 60.
  EXPECT_LE(longest, 45);
  RecordProperty("longest_episode", longest);
}

TEST(PinPadExpert, DeterministicPerSeedAndTieBreaksVary) {
  PinPadEnv env(pinPadExpertConfig());
  PinPadExpert a;
  PinPadExpert b;
  const int task = pin_pad::taskId(0, 5);  // top-left then bottom-right: many shortest paths
  EXPECT_EQ(runPinPadEpisode(env, a, task, 3).actions, runPinPadEpisode(env, b, task, 3).actions);
  // Same env episode, different expert seeds: the random tie-breaks give different paths.
  std::set<std::vector<int>> paths;
  for (std::uint32_t expert_seed = 0; expert_seed < 20; ++expert_seed) {
    env.reset(task, 3);
    a.reset(expert_seed);
    std::vector<int> actions;
    while (!env.done()) {
      const Action action = a.act(env.state());
      actions.push_back(action.discrete);
      env.step(action);
    }
    EXPECT_TRUE(env.success());
    paths.insert(actions);
  }
  EXPECT_GT(paths.size(), 1u);
}

TEST(PinPadExpert, LeavesTheFirstPadTowardTheSecond) {
  PinPadExpert expert;
  expert.reset(0);
  EnvState s;
  s.task_id = pin_pad::taskId(0, 1);  // top-left then top-right
  s.agent_position.x = 2;             // centre of top-left
  s.agent_position.y = 2;
  s.pads_pressed = {0};
  EXPECT_EQ(expert.act(s).discrete, pin_pad::RIGHT);  // the only shortest direction

  // On the first pad without having entered it (not a start the env produces): step off.
  s.pads_pressed.clear();
  for (std::uint32_t seed = 0; seed < 10; ++seed) {
    expert.reset(seed);
    const int m = expert.act(s).discrete;
    EXPECT_TRUE(m == pin_pad::RIGHT || m == pin_pad::DOWN) << m;
  }
}

TEST(PinPadExpert, MakeExpertGivesThePinPadExpert) {
  PinPadEnv env(pinPadExpertConfig());
  auto expert = makeExpert("pinpad");
  ASSERT_NE(expert, nullptr);
  PinPadExpert reference;
  int successes = 0;
  for (int task = 0; task < pin_pad::NUM_TASKS; ++task) {
    const std::uint32_t seed = 7919u * task;
    const PinPadRun run = runPinPadEpisode(env, *expert, task, seed);
    successes += run.final_state.success;
    EXPECT_EQ(run.actions, runPinPadEpisode(env, reference, task, seed).actions);
  }
  EXPECT_EQ(successes, pin_pad::NUM_TASKS);
}

TEST(PinPadExpert, NoopWhenDoneOrNoTask) {
  PinPadExpert expert;
  EnvState s;
  s.agent_position.x = 6;
  s.agent_position.y = 6;
  s.task_id = -1;
  EXPECT_EQ(expert.act(s).type, ActionType::Discrete);
  EXPECT_EQ(expert.act(s).discrete, pin_pad::NOOP);
  s.task_id = 30;
  EXPECT_EQ(expert.act(s).discrete, pin_pad::NOOP);
  s.task_id = 3;
  s.done = true;
  EXPECT_EQ(expert.act(s).discrete, pin_pad::NOOP);
}

}  // namespace
}  // namespace ssosil_sim

// ---- pointmass ----

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "experts/point_mass_expert.h"
#include "ssosil_sim/dart_noise.h"
#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/expert.h"
#include "ssosil_sim/point_mass_env.h"

namespace ssosil_sim {
namespace {

EnvConfig pointMassExpertConfig() {
  EnvConfig config;
  config.env = "pointmass";
  return config;
}

// The env renders offscreen; without a GL context these tests are skipped.
#define POINT_MASS_ENV_OR_SKIP(var)                         \
  std::unique_ptr<Env> var;                                 \
  try {                                                     \
    var = makeEnv(pointMassExpertConfig());                 \
  } catch (const RenderError& e) {                          \
    GTEST_SKIP() << "no headless GL context: " << e.what(); \
  }

EnvState pointMassState(double ax, double ay, double tx, double ty) {
  EnvState s;
  s.task_id = 0;
  s.agent_position = {ax, ay};
  s.object_positions = {{tx, ty}, {-tx, -ty}};
  s.object_ids = {0, 6};
  return s;
}

TEST(PointMassExpert, SucceedsOnSeededEpisodesOfAllTasks) {
  POINT_MASS_ENV_OR_SKIP(env);
  auto expert = makeExpert("pointmass");
  const int episodes = 300;  // 30 per task, under the default success rule
  int successes = 0;
  for (int e = 0; e < episodes; ++e) {
    const int task = e % env->numTasks();
    const std::uint32_t seed = 5000u + static_cast<std::uint32_t>(e);
    env->reset(task, seed);
    expert->reset(seed);
    while (!env->done()) {
      const ActionCheck check = env->step(expert->act(env->state()));
      ASSERT_NE(check, ActionCheck::Rejected);
      ASSERT_NE(check, ActionCheck::Clamped);  // the expert clips its own output
    }
    if (env->success()) ++successes;
  }
  EXPECT_GE(successes, static_cast<int>(std::ceil(0.99 * episodes)))
      << successes << "/" << episodes;
}

TEST(PointMassExpert, DemosEndWithTheAgentOnTheTarget) {
  // A demo's final frame (the pointmass demo encoder's input) must show the agent on the
  // target: every expert episode ends by the success rule, on the target.
  POINT_MASS_ENV_OR_SKIP(env);
  auto expert = makeExpert("pointmass");
  for (int e = 0; e < 50; ++e) {
    const std::uint32_t seed = 77u + static_cast<std::uint32_t>(e);
    env->reset(e % env->numTasks(), seed);
    expert->reset(seed);
    while (!env->done()) env->step(expert->act(env->state()));
    const EnvState s = env->state();
    const double d = std::hypot(s.agent_position.x - s.object_positions[0].x,
                                s.agent_position.y - s.object_positions[0].y);
    EXPECT_TRUE(s.success) << "episode " << e;
    EXPECT_LE(d, point_mass::OBJECT_RADIUS) << "episode " << e;
    EXPECT_LT(s.step, env->maxSteps()) << "episode " << e;
  }
}

TEST(PointMassExpert, DeterministicPerSeedAndNoisy) {
  PointMassExpert a, b;
  const EnvState s = pointMassState(0.0, 0.0, 0.05, -0.03);  // small error: not saturated
  a.reset(3);
  b.reset(3);
  std::vector<float> first;
  for (int i = 0; i < 20; ++i) {
    const Action x = a.act(s), y = b.act(s);
    ASSERT_EQ(x.continuous, y.continuous);
    first.insert(first.end(), x.continuous.begin(), x.continuous.end());
  }
  b.reset(4);
  bool differs = false;
  for (int i = 0; i < 20; ++i) differs = differs || b.act(s).continuous != a.act(s).continuous;
  EXPECT_TRUE(differs);
  // Re-seeding replays the noise.
  a.reset(3);
  std::vector<float> again;
  for (int i = 0; i < 20; ++i) {
    const Action x = a.act(s);
    again.insert(again.end(), x.continuous.begin(), x.continuous.end());
  }
  EXPECT_EQ(first, again);
}

TEST(PointMassExpert, PushesTowardTheTargetWithinRange) {
  PointMassExpert expert;
  expert.reset(1);
  const Action right_up = expert.act(pointMassState(-0.5, -0.5, 0.5, 0.5));
  ASSERT_EQ(right_up.type, ActionType::Continuous);
  ASSERT_EQ(right_up.continuous.size(), 2u);
  EXPECT_EQ(right_up.continuous[0], 1.0f);  // far away: saturated toward the target
  EXPECT_EQ(right_up.continuous[1], 1.0f);
  const Action left_down = expert.act(pointMassState(0.5, 0.5, -0.5, -0.5));
  EXPECT_EQ(left_down.continuous[0], -1.0f);
  EXPECT_EQ(left_down.continuous[1], -1.0f);
  for (int i = 0; i < 200; ++i) {
    const Action a = expert.act(pointMassState(0.01 * i - 1.0, 0.9, 0.3, -0.2));
    for (float v : a.continuous) {
      EXPECT_GE(v, -1.0f);
      EXPECT_LE(v, 1.0f);
    }
  }
}

TEST(PointMassExpert, ZeroActionWithoutTarget) {
  auto expert = makeExpert("pointmass");
  expert->reset(0);
  const Action a = expert->act(EnvState());
  EXPECT_EQ(a.type, ActionType::Continuous);
  EXPECT_EQ(a.continuous, (std::vector<float>{0.0f, 0.0f}));
}

}  // namespace
}  // namespace ssosil_sim

namespace ssosil_sim {
namespace {

TEST(DartNoise, RefusesLevelsOutsideZeroToOne) {
  for (double bad : {-0.1, 1.5, std::nan("")}) {
    try {
      DartNoise noise(bad);
      FAIL() << "accepted " << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("dart_noise"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(DartNoise(0.0));
  EXPECT_NO_THROW(DartNoise(1.0));
}

TEST(DartNoise, PerturbsTheExecutedActionOnlyWhenEnabledAndPerSeed) {
  const Action clean = Action::makeContinuous(0.5f, -0.99f);
  DartNoise off;
  off.reset(1);
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.perturb(clean).continuous, clean.continuous);

  DartNoise a(0.3), b(0.3);
  a.reset(7);
  b.reset(7);
  int changed = 0;
  std::vector<float> first;
  for (int i = 0; i < 50; ++i) {
    const Action x = a.perturb(clean);
    ASSERT_EQ(x.continuous, b.perturb(clean).continuous) << "same seed, same noise";
    for (float v : x.continuous) EXPECT_TRUE(v >= -1.0f && v <= 1.0f) << v;
    changed += x.continuous != clean.continuous ? 1 : 0;
    first.insert(first.end(), x.continuous.begin(), x.continuous.end());
  }
  EXPECT_EQ(changed, 50);
  a.reset(7);
  EXPECT_EQ(a.perturb(clean).continuous, std::vector<float>(first.begin(), first.begin() + 2));

  // Pinpad: at level 1 every move is redrawn, uniformly over the five.
  DartNoise moves(1.0);
  moves.reset(3);
  std::set<int> seen;
  for (int i = 0; i < 200; ++i) {
    const int m = moves.perturb(Action::makeDiscrete(pin_pad::UP)).discrete;
    ASSERT_TRUE(m >= 0 && m < pin_pad::NUM_MOVES);
    seen.insert(m);
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(pin_pad::NUM_MOVES));
}

}  // namespace
}  // namespace ssosil_sim
