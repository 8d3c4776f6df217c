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
