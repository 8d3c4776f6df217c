// Unit tests of the pinpad layout and environment (no ROS, no MuJoCo).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ssosil_sim/errors.h"
#include "ssosil_sim/pin_pad_env.h"
#include "ssosil_sim/pin_pad_layout.h"

namespace ssosil_sim {
namespace {

namespace pp = pin_pad;

constexpr int TL = 0, TR = 1, ML = 2, MR = 3, BL = 4, BR = 5;  // pad indices

EnvConfig pinPadConfig(int max_steps = 60) {
  EnvConfig config;
  config.env = "pinpad";
  config.pinpad_max_steps = max_steps;
  return config;
}

Action move(int m) { return Action::makeDiscrete(m); }

int agentRow(const Env& env) { return static_cast<int>(env.state().agent_position.y); }
int agentCol(const Env& env) { return static_cast<int>(env.state().agent_position.x); }

// Resets with the first seed whose random start is (row, col), so moves can be scripted.
std::uint32_t resetAt(PinPadEnv& env, int task, int row, int col) {
  for (std::uint32_t seed = 0; seed < 200000; ++seed) {
    env.reset(task, seed);
    if (agentRow(env) == row && agentCol(env) == col) return seed;
  }
  ADD_FAILURE() << "no seed starts at (" << row << ", " << col << ")";
  return 0;
}

PinPadEnv::Rgb pixel(const Image& image, int row, int col) {
  const std::uint8_t* px = &image.rgb[3 * (row * image.width + col)];
  return {px[0], px[1], px[2]};
}

void expectSameState(const EnvState& a, const EnvState& b) {
  EXPECT_EQ(a.task_id, b.task_id);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.agent_position.x, b.agent_position.x);
  EXPECT_EQ(a.agent_position.y, b.agent_position.y);
  EXPECT_EQ(a.object_ids, b.object_ids);
  EXPECT_EQ(a.pads_pressed, b.pads_pressed);
  EXPECT_EQ(a.done, b.done);
  EXPECT_EQ(a.success, b.success);
  ASSERT_EQ(a.object_positions.size(), b.object_positions.size());
  for (size_t i = 0; i < a.object_positions.size(); ++i) {
    EXPECT_EQ(a.object_positions[i].x, b.object_positions[i].x);
    EXPECT_EQ(a.object_positions[i].y, b.object_positions[i].y);
  }
}

void steps(PinPadEnv& env, int m, int n) {
  for (int i = 0; i < n; ++i) ASSERT_EQ(env.step(move(m)), ActionCheck::Applied);
}

// ---- layout ----

TEST(PinPadLayout, WallBorderOnly) {
  for (int r = 0; r < pp::ROWS; ++r) {
    for (int c = 0; c < pp::COLS; ++c) {
      const bool border = r == 0 || r == pp::ROWS - 1 || c == 0 || c == pp::COLS - 1;
      EXPECT_EQ(pp::isWall(r, c), border) << r << "," << c;
    }
  }
  EXPECT_TRUE(pp::isWall(-1, 5));
  EXPECT_TRUE(pp::isWall(5, pp::COLS));
  EXPECT_EQ(pp::ROWS, 14);
  EXPECT_EQ(pp::COLS, 16);
}

TEST(PinPadLayout, PadsMatchTheSixPadLayout) {
  const auto& pads = pp::pads();
  const int expected[pp::NUM_PADS][4] = {{1, 3, 1, 3},   {1, 3, 12, 14}, {5, 8, 1, 3},
                                         {5, 8, 12, 14}, {10, 12, 1, 3}, {10, 12, 12, 14}};
  for (int p = 0; p < pp::NUM_PADS; ++p) {
    EXPECT_EQ(pads[p].row0, expected[p][0]);
    EXPECT_EQ(pads[p].row1, expected[p][1]);
    EXPECT_EQ(pads[p].col0, expected[p][2]);
    EXPECT_EQ(pads[p].col1, expected[p][3]);
  }
  // padAt agrees with the rectangles everywhere, and pads never touch walls' cells.
  int pad_cells = 0;
  for (int r = 0; r < pp::ROWS; ++r) {
    for (int c = 0; c < pp::COLS; ++c) {
      int inside = -1;
      for (int p = 0; p < pp::NUM_PADS; ++p) {
        if (r >= pads[p].row0 && r <= pads[p].row1 && c >= pads[p].col0 && c <= pads[p].col1) {
          inside = p;
        }
      }
      EXPECT_EQ(pp::padAt(r, c), inside) << r << "," << c;
      if (inside >= 0) {
        EXPECT_FALSE(pp::isWall(r, c));
        ++pad_cells;
      }
    }
  }
  EXPECT_EQ(pad_cells, 4 * 9 + 2 * 12);
  EXPECT_EQ(pp::padAt(4, 2), -1);
  EXPECT_EQ(pp::padAt(6, 7), -1);
  EXPECT_EQ(pp::padAt(-3, -3), -1);
}

TEST(PinPadLayout, TaskMappingRoundTripsOverAllOrderedPairs) {
  ASSERT_EQ(pp::NUM_TASKS, 30);
  std::set<std::pair<int, int>> pairs;
  for (int t = 0; t < pp::NUM_TASKS; ++t) {
    const int a = pp::taskFirstPad(t);
    const int b = pp::taskSecondPad(t);
    EXPECT_GE(a, 0);
    EXPECT_LT(a, pp::NUM_PADS);
    EXPECT_GE(b, 0);
    EXPECT_LT(b, pp::NUM_PADS);
    EXPECT_NE(a, b);
    EXPECT_EQ(a, t / 5);
    EXPECT_EQ(pp::taskId(a, b), t);
    pairs.insert({a, b});
  }
  EXPECT_EQ(pairs.size(), 30u);
  EXPECT_EQ(pp::taskId(TL, TR), 0);
  EXPECT_EQ(pp::taskId(BR, BL), 29);
}

TEST(PinPadLayout, NamesAndBadIndices) {
  EXPECT_EQ(pp::padName(TL), "top-left");
  EXPECT_EQ(pp::padName(TR), "top-right");
  EXPECT_EQ(pp::padName(ML), "middle-left");
  EXPECT_EQ(pp::padName(MR), "middle-right");
  EXPECT_EQ(pp::padName(BL), "bottom-left");
  EXPECT_EQ(pp::padName(BR), "bottom-right");
  EXPECT_THROW(pp::padName(6), SimError);
  EXPECT_THROW(pp::taskFirstPad(30), UnknownTaskError);
  EXPECT_THROW(pp::taskSecondPad(-1), UnknownTaskError);
  EXPECT_THROW(pp::taskId(2, 2), UnknownTaskError);
  EXPECT_THROW(pp::taskId(0, 6), UnknownTaskError);
}

// ---- environment ----

TEST(PinPadEnv, Metadata) {
  PinPadEnv env(pinPadConfig());
  EXPECT_EQ(env.name(), "pinpad");
  EXPECT_EQ(env.numTasks(), 30);
  EXPECT_EQ(env.actionType(), ActionType::Discrete);
  EXPECT_EQ(env.actionDim(), 5);
  EXPECT_EQ(env.maxSteps(), 60);
  EXPECT_EQ(env.imageWidth(), 16);
  EXPECT_EQ(env.imageHeight(), 16);
  EXPECT_EQ(env.taskName(0), "top-left then top-right");
  EXPECT_EQ(env.taskName(pp::taskId(TL, BR)), "top-left then bottom-right");
  EXPECT_EQ(env.taskName(29), "bottom-right then bottom-left");
  EXPECT_THROW(env.taskName(30), UnknownTaskError);
  EXPECT_EQ(PinPadEnv(pinPadConfig(7)).maxSteps(), 7);
}

TEST(PinPadEnv, RejectsBadConfig) {
  EXPECT_THROW(PinPadEnv(pinPadConfig(0)), ConfigError);
  EXPECT_THROW(PinPadEnv(pinPadConfig(-5)), ConfigError);
}

TEST(PinPadEnv, NoEpisodeBeforeReset) {
  PinPadEnv env(pinPadConfig());
  EXPECT_TRUE(env.done());
  EXPECT_EQ(env.state().task_id, -1);
  EXPECT_EQ(env.step(move(pp::UP)), ActionCheck::Rejected);
  EXPECT_EQ(env.image().rgb.size(), 16u * 16u * 3u);
}

TEST(PinPadEnv, ResetStartsOnFreeFloorWithPermutedColours) {
  PinPadEnv env(pinPadConfig());
  for (std::uint32_t seed = 0; seed < 200; ++seed) {
    const int task = static_cast<int>(seed % 30);
    env.reset(task, seed);
    const EnvState s = env.state();
    EXPECT_EQ(s.task_id, task);
    EXPECT_EQ(s.seed, seed);
    EXPECT_EQ(s.step, 0);
    EXPECT_FALSE(s.done);
    EXPECT_FALSE(s.success);
    EXPECT_TRUE(s.pads_pressed.empty());
    EXPECT_EQ(s.agent_velocity.x, 0.0);
    EXPECT_EQ(s.agent_velocity.y, 0.0);
    const int r = static_cast<int>(s.agent_position.y);
    const int c = static_cast<int>(s.agent_position.x);
    EXPECT_FALSE(pp::isWall(r, c));
    EXPECT_EQ(pp::padAt(r, c), -1);
    std::vector<int> ids = s.object_ids;
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    ASSERT_EQ(s.object_positions.size(), 6u);
  }
  // Pad centres: x = centre column, y = centre row.
  const EnvState s = env.state();
  EXPECT_DOUBLE_EQ(s.object_positions[TL].x, 2.0);
  EXPECT_DOUBLE_EQ(s.object_positions[TL].y, 2.0);
  EXPECT_DOUBLE_EQ(s.object_positions[MR].x, 13.0);
  EXPECT_DOUBLE_EQ(s.object_positions[MR].y, 6.5);
  EXPECT_DOUBLE_EQ(s.object_positions[BL].x, 2.0);
  EXPECT_DOUBLE_EQ(s.object_positions[BL].y, 11.0);
}

TEST(PinPadEnv, MovesAndWallsBlock) {
  PinPadEnv env(pinPadConfig());
  resetAt(env, 0, 4, 6);
  ASSERT_EQ(env.step(move(pp::UP)), ActionCheck::Applied);
  EXPECT_EQ(agentRow(env), 3);
  EXPECT_EQ(agentCol(env), 6);
  steps(env, pp::UP, 2);
  EXPECT_EQ(agentRow(env), 1);
  steps(env, pp::UP, 3);  // into the top wall: stays, but the steps count
  EXPECT_EQ(agentRow(env), 1);
  EXPECT_EQ(agentCol(env), 6);
  EXPECT_EQ(env.state().step, 6);
  steps(env, pp::LEFT, 1);
  EXPECT_EQ(agentCol(env), 5);
  steps(env, pp::RIGHT, 2);
  EXPECT_EQ(agentCol(env), 7);
  steps(env, pp::DOWN, 1);
  EXPECT_EQ(agentRow(env), 2);
  steps(env, pp::NOOP, 1);
  EXPECT_EQ(agentRow(env), 2);
  EXPECT_EQ(agentCol(env), 7);
  EXPECT_TRUE(env.state().pads_pressed.empty());

  // Right wall next to a pad-free row.
  resetAt(env, 0, 9, 14);
  steps(env, pp::RIGHT, 2);
  EXPECT_EQ(agentCol(env), 14);
  EXPECT_EQ(agentRow(env), 9);
}

TEST(PinPadEnv, SuccessFirstThenSecond) {
  PinPadEnv env(pinPadConfig());
  resetAt(env, pp::taskId(TL, TR), 4, 2);
  steps(env, pp::UP, 1);  // onto top-left
  EXPECT_EQ(env.state().pads_pressed, std::vector<int>{TL});
  EXPECT_FALSE(env.done());
  steps(env, pp::RIGHT, 9);  // along row 3 to column 11, still short of top-right
  EXPECT_EQ(env.state().pads_pressed, std::vector<int>{TL});
  EXPECT_FALSE(env.done());
  steps(env, pp::RIGHT, 1);  // onto top-right
  const EnvState s = env.state();
  EXPECT_EQ(s.pads_pressed, (std::vector<int>{TL, TR}));
  EXPECT_TRUE(s.done);
  EXPECT_TRUE(s.success);
  EXPECT_EQ(s.step, 11);
}

TEST(PinPadEnv, WrongFirstPadFails) {
  // Middle-left, then top-left: the right second pad after the wrong first one, and the
  // task's two pads in reverse order.
  for (int task : {pp::taskId(BL, TL), pp::taskId(TL, ML)}) {
    PinPadEnv env(pinPadConfig());
    resetAt(env, task, 4, 2);
    steps(env, pp::DOWN, 1);  // middle-left first
    EXPECT_EQ(env.state().pads_pressed, std::vector<int>{ML});
    EXPECT_FALSE(env.done());
    steps(env, pp::UP, 2);  // off, then onto top-left: two distinct pads
    const EnvState s = env.state();
    EXPECT_EQ(s.pads_pressed, (std::vector<int>{ML, TL}));
    EXPECT_TRUE(s.done);
    EXPECT_FALSE(s.success) << env.taskName(task);
  }
}

TEST(PinPadEnv, WrongSecondPadFails) {
  PinPadEnv env(pinPadConfig());
  resetAt(env, pp::taskId(TL, TR), 4, 2);
  steps(env, pp::UP, 1);    // top-left, right
  steps(env, pp::DOWN, 2);  // off, then middle-left: wrong second pad
  EXPECT_TRUE(env.done());
  EXPECT_FALSE(env.success());
  EXPECT_EQ(env.state().pads_pressed, (std::vector<int>{TL, ML}));
}

TEST(PinPadEnv, ReenteringTheSamePadIsRecordedButNotASecondPad) {
  PinPadEnv env(pinPadConfig());
  resetAt(env, pp::taskId(ML, BL), 4, 2);
  steps(env, pp::DOWN, 1);  // middle-left
  steps(env, pp::UP, 1);    // off
  steps(env, pp::DOWN, 1);  // middle-left again
  EXPECT_EQ(env.state().pads_pressed, (std::vector<int>{ML, ML}));
  EXPECT_FALSE(env.done());
  steps(env, pp::DOWN, 3);  // walking across the pad (rows 6-8) is no entry
  EXPECT_EQ(env.state().pads_pressed, (std::vector<int>{ML, ML}));
  steps(env, pp::DOWN, 2);  // row 9 (floor), row 10 (bottom-left)
  EXPECT_TRUE(env.done());
  EXPECT_TRUE(env.success());
  EXPECT_EQ(env.state().pads_pressed, (std::vector<int>{ML, ML, BL}));
}

TEST(PinPadEnv, NoopAndWallBumpOnAPadAreNoEntry) {
  PinPadEnv env(pinPadConfig());
  resetAt(env, pp::taskId(TR, TL), 4, 13);
  steps(env, pp::UP, 1);
  steps(env, pp::NOOP, 2);
  steps(env, pp::UP, 4);  // to row 1, then into the wall
  steps(env, pp::RIGHT, 3);
  EXPECT_EQ(env.state().pads_pressed, std::vector<int>{TR});
  EXPECT_FALSE(env.done());
}

TEST(PinPadEnv, DoneAtTheStepLimit) {
  for (int limit : {1, 5, 60}) {
    PinPadEnv env(pinPadConfig(limit));
    env.reset(3, 11);
    for (int i = 0; i < limit - 1; ++i) {
      ASSERT_EQ(env.step(move(pp::NOOP)), ActionCheck::Applied);
      ASSERT_FALSE(env.done()) << "step " << i + 1 << " of " << limit;
    }
    ASSERT_EQ(env.step(move(pp::NOOP)), ActionCheck::Applied);
    EXPECT_TRUE(env.done());
    EXPECT_FALSE(env.success());
    EXPECT_EQ(env.state().step, limit);
    EXPECT_EQ(env.step(move(pp::NOOP)), ActionCheck::Rejected);
    EXPECT_EQ(env.state().step, limit);
  }
}

TEST(PinPadEnv, SuccessOnTheLastAllowedStepCounts) {
  PinPadEnv env(pinPadConfig(2));
  resetAt(env, pp::taskId(ML, TL), 4, 2);
  steps(env, pp::DOWN, 1);  // middle-left
  EXPECT_FALSE(env.done());
  steps(env, pp::UP, 1);  // back on row 4 when the limit hits: failure

  EXPECT_TRUE(env.done());
  EXPECT_FALSE(env.success());

  PinPadEnv env3(pinPadConfig(3));
  resetAt(env3, pp::taskId(ML, TL), 4, 2);
  steps(env3, pp::DOWN, 1);
  steps(env3, pp::UP, 2);  // top-left entered on step 3, the last one
  EXPECT_TRUE(env3.done());
  EXPECT_TRUE(env3.success());
}

TEST(PinPadEnv, RejectedActionsDoNotAdvance) {
  PinPadEnv env(pinPadConfig());
  resetAt(env, pp::taskId(TL, TR), 4, 6);
  steps(env, pp::DOWN, 1);
  const EnvState before = env.state();
  const std::vector<std::uint8_t> image_before = env.image().rgb;
  EXPECT_EQ(env.step(Action::makeContinuous(0.5f, 0.5f)), ActionCheck::Rejected);
  Action wrong_type = Action::makeDiscrete(pp::UP);
  wrong_type.type = ActionType::Continuous;
  EXPECT_EQ(env.step(wrong_type), ActionCheck::Rejected);
  EXPECT_EQ(env.step(move(-1)), ActionCheck::Rejected);
  EXPECT_EQ(env.step(move(5)), ActionCheck::Rejected);
  EXPECT_EQ(env.step(move(1000)), ActionCheck::Rejected);
  expectSameState(env.state(), before);
  EXPECT_EQ(env.image().rgb, image_before);

  // After done.
  resetAt(env, pp::taskId(TL, ML), 4, 2);
  steps(env, pp::UP, 1);
  steps(env, pp::DOWN, 2);
  ASSERT_TRUE(env.done());
  const EnvState done_state = env.state();
  for (int m = 0; m < pp::NUM_MOVES; ++m) EXPECT_EQ(env.step(move(m)), ActionCheck::Rejected);
  expectSameState(env.state(), done_state);
}

TEST(PinPadEnv, UnknownTaskThrowsAndLeavesTheEpisode) {
  PinPadEnv env(pinPadConfig());
  env.reset(7, 1234);
  steps(env, pp::RIGHT, 2);
  const EnvState before = env.state();
  const std::vector<std::uint8_t> image_before = env.image().rgb;
  for (int bad : {-1, 30, 1000}) {
    try {
      env.reset(bad, 99);
      ADD_FAILURE() << "reset(" << bad << ") did not throw";
    } catch (const UnknownTaskError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::to_string(bad)), std::string::npos) << what;
      EXPECT_NE(what.find("0..29"), std::string::npos) << what;
    }
    expectSameState(env.state(), before);
    EXPECT_EQ(env.image().rgb, image_before);
  }
  EXPECT_EQ(env.step(move(pp::LEFT)), ActionCheck::Applied);  // the episode goes on
  EXPECT_EQ(env.state().step, before.step + 1);
}

TEST(PinPadEnv, DeterministicForTheSameSeed) {
  PinPadEnv a(pinPadConfig());
  PinPadEnv b(pinPadConfig());
  for (std::uint32_t seed : {0u, 1u, 42u, 4000000000u}) {
    const int task = static_cast<int>(seed % 30);
    a.reset(task, seed);
    b.reset(task, seed);
    std::mt19937 actions(seed + 1);
    while (!a.done()) {
      ASSERT_EQ(a.image().rgb, b.image().rgb);
      expectSameState(a.state(), b.state());
      const Action act = move(static_cast<int>(actions() % 5));
      ASSERT_EQ(a.step(act), b.step(act));
    }
    EXPECT_TRUE(b.done());
    EXPECT_EQ(a.image().rgb, b.image().rgb);
    expectSameState(a.state(), b.state());
  }
  // Resetting the same env again replays the same episode start.
  a.reset(5, 77);
  const std::vector<std::uint8_t> first = a.image().rgb;
  a.step(move(pp::UP));
  a.reset(5, 77);
  EXPECT_EQ(a.image().rgb, first);
}

TEST(PinPadEnv, SeedsVaryColoursAndStart) {
  PinPadEnv env(pinPadConfig());
  std::set<std::vector<int>> colourings;
  std::set<std::pair<int, int>> starts;
  for (std::uint32_t seed = 0; seed < 300; ++seed) {
    env.reset(0, seed);
    colourings.insert(env.state().object_ids);
    starts.insert({agentRow(env), agentCol(env)});
  }
  EXPECT_GT(colourings.size(), 100u);  // of 720 permutations
  EXPECT_GT(starts.size(), 60u);       // of 108 free cells
  // The task does not influence the random draw: a task is a pad position, not a colour.
  env.reset(0, 5);
  const EnvState s0 = env.state();
  env.reset(17, 5);
  EXPECT_EQ(env.state().object_ids, s0.object_ids);
  EXPECT_EQ(env.state().agent_position.x, s0.agent_position.x);
}

TEST(PinPadEnv, ImageShowsLayoutPadsAndAgent) {
  PinPadEnv env(pinPadConfig());
  const auto& palette = PinPadEnv::palette();
  std::set<PinPadEnv::Rgb> distinct(palette.begin(), palette.end());
  distinct.insert(PinPadEnv::FLOOR_RGB);
  distinct.insert(PinPadEnv::WALL_RGB);
  distinct.insert(PinPadEnv::AGENT_RGB);
  EXPECT_EQ(distinct.size(), 9u);

  for (std::uint32_t seed = 0; seed < 20; ++seed) {
    env.reset(static_cast<int>(seed), seed);
    const Image& image = env.image();
    ASSERT_EQ(image.width, 16);
    ASSERT_EQ(image.height, 16);
    ASSERT_EQ(image.rgb.size(), 16u * 16u * 3u);
    const EnvState s = env.state();
    const int ar = agentRow(env);
    const int ac = agentCol(env);
    for (int r = 0; r < pp::ROWS; ++r) {
      for (int c = 0; c < pp::COLS; ++c) {
        const int pad = pp::padAt(r, c);
        PinPadEnv::Rgb expected = PinPadEnv::FLOOR_RGB;
        if (r == ar && c == ac) {
          expected = PinPadEnv::AGENT_RGB;
        } else if (pp::isWall(r, c)) {
          expected = PinPadEnv::WALL_RGB;
        } else if (pad >= 0) {
          expected = palette[s.object_ids[pad]];
        }
        ASSERT_EQ(pixel(image, r, c), expected) << r << "," << c;
      }
    }
    for (int r = 14; r < 16; ++r) {
      for (int c = 0; c < 16; ++c) ASSERT_EQ(pixel(image, r, c), PinPadEnv::FLOOR_RGB);
    }
  }
}

TEST(PinPadEnv, StatusBarShowsPressedPads) {
  PinPadEnv env(pinPadConfig());
  resetAt(env, pp::taskId(TL, TR), 4, 2);
  const auto& palette = PinPadEnv::palette();
  const EnvState s = env.state();
  const PinPadEnv::Rgb tl_colour = palette[s.object_ids[TL]];
  const PinPadEnv::Rgb tr_colour = palette[s.object_ids[TR]];
  EXPECT_EQ(pixel(env.image(), 1, 1), tl_colour);
  EXPECT_EQ(pixel(env.image(), 1, 14), tr_colour);

  steps(env, pp::UP, 1);
  {
    const Image& image = env.image();
    EXPECT_EQ(pixel(image, 3, 2), PinPadEnv::AGENT_RGB);  // agent drawn over the pad
    EXPECT_EQ(pixel(image, 3, 3), tl_colour);
    for (int r = 14; r < 16; ++r) {
      for (int c = 0; c < 8; ++c) EXPECT_EQ(pixel(image, r, c), tl_colour);
      for (int c = 8; c < 16; ++c) EXPECT_EQ(pixel(image, r, c), PinPadEnv::FLOOR_RGB);
    }
  }
  steps(env, pp::RIGHT, 10);
  ASSERT_TRUE(env.success());
  const Image& image = env.image();
  EXPECT_EQ(pixel(image, 3, 12), PinPadEnv::AGENT_RGB);
  for (int r = 14; r < 16; ++r) {
    for (int c = 0; c < 8; ++c) EXPECT_EQ(pixel(image, r, c), tl_colour);
    for (int c = 8; c < 16; ++c) EXPECT_EQ(pixel(image, r, c), tr_colour);
  }
}

}  // namespace
}  // namespace ssosil_sim

// catkin_add_gtest links GTest::gtest without gtest_main.
int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
