// Unit tests of the demonstrators other than the expert: each does the task (the goal is the
// expert's) and moves the way its name says, differently from the expert, per seed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ssosil_sim/demonstrator.h"
#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/pin_pad_layout.h"

namespace ssosil_sim {
namespace {

struct Episode {
  std::vector<Action> actions;
  std::vector<EnvState> states;  // the state each action answered
  EnvState final_state;
};

Episode runEpisode(Env& env, Expert& demonstrator, int task, std::uint32_t seed) {
  env.reset(task, seed);
  demonstrator.reset(seed);
  Episode e;
  while (!env.done()) {
    e.states.push_back(env.state());
    e.actions.push_back(demonstrator.act(e.states.back()));
    if (env.step(e.actions.back()) == ActionCheck::Rejected) {
      ADD_FAILURE() << "action rejected";
      break;
    }
  }
  e.final_state = env.state();
  return e;
}

std::unique_ptr<Env> makeEnvOrNull(const std::string& name) {
  EnvConfig config;
  config.env = name;
  try {
    return makeEnv(config);
  } catch (const RenderError&) {
    return nullptr;  // no headless GL context
  }
}

bool sameActions(const Episode& a, const Episode& b) {
  if (a.actions.size() != b.actions.size()) return false;
  for (std::size_t i = 0; i < a.actions.size(); ++i)
    if (a.actions[i].continuous != b.actions[i].continuous ||
        a.actions[i].discrete != b.actions[i].discrete)
      return false;
  return true;
}

TEST(Demonstrators, NamesPerEnvAndRefusals) {
  const std::vector<std::string> pm = demonstratorNames("pointmass");
  const std::vector<std::string> pp = demonstratorNames("pinpad");
  EXPECT_EQ(pm.front(), "expert");
  EXPECT_EQ(pp.front(), "expert");
  EXPECT_GE(pm.size(), 4u);
  EXPECT_GE(pp.size(), 4u);
  EXPECT_EQ(demonstratorNames("reacher"), std::vector<std::string>{"expert"});
  try {
    makeDemonstrator("pinpad", "teleop");
    FAIL() << "pinpad has no teleop demonstrator";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hesitant"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeDemonstrator("pointmass", "Expert"), ConfigError);
  EXPECT_THROW(makeDemonstrator("reacher", "slow", "scene.yaml"), ConfigError);
  EXPECT_THROW(makeDemonstrator("nosuchenv", "expert"), ConfigError);
}

// Every demonstrator of both built-ins: does the task on (nearly) every seeded episode, is a
// function of the seed, and is not the expert.
TEST(Demonstrators, EachDoesTheTaskDeterministicallyAndUnlikeTheExpert) {
  for (const std::string env_name : {"pointmass", "pinpad"}) {
    std::unique_ptr<Env> env = makeEnvOrNull(env_name);
    if (!env) GTEST_SKIP() << "no headless GL context";
    auto expert = makeDemonstrator(env_name, "expert");
    for (const std::string& name : demonstratorNames(env_name)) {
      if (name == "expert") continue;
      auto a = makeDemonstrator(env_name, name);
      auto b = makeDemonstrator(env_name, name);
      const int episodes = 60;
      int successes = 0;
      int unlike_expert = 0;
      for (int i = 0; i < episodes; ++i) {
        const int task = i % env->numTasks();
        const std::uint32_t seed = 4100u + static_cast<std::uint32_t>(i);
        const Episode ea = runEpisode(*env, *a, task, seed);
        const Episode eb = runEpisode(*env, *b, task, seed);
        EXPECT_TRUE(sameActions(ea, eb)) << env_name << " " << name << " seed " << seed;
        successes += ea.final_state.success ? 1 : 0;
        unlike_expert += sameActions(ea, runEpisode(*env, *expert, task, seed)) ? 0 : 1;
      }
      EXPECT_GE(successes, episodes * 9 / 10) << env_name << " " << name;
      EXPECT_GE(unlike_expert, episodes * 4 / 5) << env_name << " " << name;
    }
  }
}

TEST(Demonstrators, PointMassStylesMoveAsNamed) {
  std::unique_ptr<Env> env = makeEnvOrNull("pointmass");
  if (!env) GTEST_SKIP() << "no headless GL context";
  auto slow = makeDemonstrator("pointmass", "slow");
  auto keys = makeDemonstrator("pointmass", "teleop");
  auto hesitant = makeDemonstrator("pointmass", "hesitant");
  auto detour = makeDemonstrator("pointmass", "detour");
  auto edge = makeDemonstrator("pointmass", "edge");
  auto varied = makeDemonstrator("pointmass", "varied_end");
  std::vector<double> varied_ends;
  int pauses = 0;
  int wide = 0;
  for (int i = 0; i < 20; ++i) {
    const std::uint32_t seed = 900u + static_cast<std::uint32_t>(i);
    for (const Action& a : runEpisode(*env, *slow, i % 10, seed).actions)
      for (float u : a.continuous) EXPECT_LE(std::abs(u), 0.6f + 1e-6f);

    // Keys: full force or none per axis, changed only every 2 steps.
    const Episode k = runEpisode(*env, *keys, i % 10, seed);
    for (std::size_t t = 0; t < k.actions.size(); ++t)
      for (std::size_t d = 0; d < 2; ++d) {
        const float u = k.actions[t].continuous[d];
        EXPECT_TRUE(u == 0.0f || u == 1.0f || u == -1.0f) << u;
        if (t % 2 != 0) {
          EXPECT_EQ(u, k.actions[t - 1].continuous[d]) << "step " << t;
        }
      }

    // Hesitant: runs of >= 2 zero actions before the agent is on the target.
    const Episode h = runEpisode(*env, *hesitant, i % 10, seed);
    for (std::size_t t = 1; t + 1 < h.actions.size(); ++t)
      if (h.actions[t].continuous == std::vector<float>{0.0f, 0.0f} &&
          h.actions[t + 1].continuous == std::vector<float>{0.0f, 0.0f} && !h.states[t].success) {
        ++pauses;
        break;
      }

    // Detour: the path leaves the straight line from the start to the target by > 0.15 m.
    const Episode d = runEpisode(*env, *detour, i % 10, seed);
    const Vec2 s = d.states.front().agent_position;
    const Vec2 g = d.states.front().object_positions[0];
    const double length = std::hypot(g.x - s.x, g.y - s.y);
    double farthest = 0.0;
    for (const EnvState& st : d.states) {
      const Vec2 p = st.agent_position;
      farthest = std::max(farthest,
                          std::abs((g.x - s.x) * (p.y - s.y) - (g.y - s.y) * (p.x - s.x)) / length);
    }
    wide += farthest > 0.15 ? 1 : 0;

    // Edge: ends on the target, off its centre.
    const EnvState end = runEpisode(*env, *edge, i % 10, seed).final_state;
    const double off = std::hypot(end.agent_position.x - end.object_positions[0].x,
                                  end.agent_position.y - end.object_positions[0].y);
    EXPECT_TRUE(end.success) << "seed " << seed;
    EXPECT_GT(off, 0.06) << "seed " << seed;

    // Varied end: on the target, at offsets from its centre that vary between episodes.
    const EnvState v = runEpisode(*env, *varied, i % 10, seed).final_state;
    EXPECT_TRUE(v.success) << "seed " << seed;
    varied_ends.push_back(v.agent_position.x - v.object_positions[0].x);
  }
  const auto [lo, hi] = std::minmax_element(varied_ends.begin(), varied_ends.end());
  EXPECT_GT(*hi - *lo, 0.06);
  EXPECT_GE(pauses, 15);
  EXPECT_GE(wide, 18);
}

TEST(Demonstrators, PinPadStylesMoveAsNamed) {
  std::unique_ptr<Env> env = makeEnvOrNull("pinpad");
  if (!env) GTEST_SKIP() << "no headless GL context";
  auto expert = makeDemonstrator("pinpad", "expert");
  auto slow = makeDemonstrator("pinpad", "slow");
  auto detour = makeDemonstrator("pinpad", "detour");
  auto hesitant = makeDemonstrator("pinpad", "hesitant");
  int longer = 0;
  int paused = 0;
  for (int task = 0; task < pin_pad::NUM_TASKS; ++task) {
    const std::uint32_t seed = 300u + static_cast<std::uint32_t>(task);
    const Episode e = runEpisode(*env, *expert, task, seed);
    const Episode s = runEpisode(*env, *slow, task, seed);
    for (std::size_t t = 1; t < s.actions.size(); t += 2)
      EXPECT_EQ(s.actions[t].discrete, pin_pad::NOOP) << "task " << task << " step " << t;
    // Detours walk further than the shortest path and never press a pad the task lacks.
    const Episode d = runEpisode(*env, *detour, task, seed);
    longer += d.actions.size() > e.actions.size() ? 1 : 0;
    EXPECT_LE(d.final_state.pads_pressed.size(), 2u) << "task " << task;
    const Episode h = runEpisode(*env, *hesitant, task, seed);
    int noops = 0;
    for (const Action& a : h.actions) noops += a.discrete == pin_pad::NOOP ? 1 : 0;
    paused += noops >= 2 ? 1 : 0;
  }
  EXPECT_GE(longer, pin_pad::NUM_TASKS * 2 / 3);
  EXPECT_GE(paused, pin_pad::NUM_TASKS / 2);
}

}  // namespace
}  // namespace ssosil_sim

// catkin_add_gtest links gtest without gtest_main.
int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
