// Unit tests of the MuJoCo pointmass environment and of the shared factories / config.
// Tests that render skip (GTEST_SKIP) when no headless GL context can be created.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "make_env_or_skip.h"
#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/expert.h"
#include "ssosil_sim/point_mass_env.h"
#include "ssosil_sim/types.h"

// catkin_add_gtest links GTest::gtest without gtest_main.
int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

namespace ssosil_sim {
namespace {

namespace pm = point_mass;

EnvConfig pointMassConfig() {
  EnvConfig config;
  config.env = "pointmass";
  return config;
}

void expectSameState(const EnvState& a, const EnvState& b) {
  EXPECT_EQ(a.task_id, b.task_id);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.step, b.step);
  // Bit-identical, not approximately equal.
  EXPECT_EQ(a.agent_position.x, b.agent_position.x);
  EXPECT_EQ(a.agent_position.y, b.agent_position.y);
  EXPECT_EQ(a.agent_velocity.x, b.agent_velocity.x);
  EXPECT_EQ(a.agent_velocity.y, b.agent_velocity.y);
  ASSERT_EQ(a.object_positions.size(), b.object_positions.size());
  for (std::size_t i = 0; i < a.object_positions.size(); ++i) {
    EXPECT_EQ(a.object_positions[i].x, b.object_positions[i].x);
    EXPECT_EQ(a.object_positions[i].y, b.object_positions[i].y);
  }
  EXPECT_EQ(a.object_ids, b.object_ids);
  EXPECT_EQ(a.done, b.done);
  EXPECT_EQ(a.success, b.success);
}

double distance(const Vec2& a, const Vec2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Which of the five object colours a pixel shows, or -1 (floor, wall, agent, edges).
int pixelColour(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  if (r > 150 && g < 90 && b < 90) return 0;    // red
  if (g > 130 && r < 90 && b < 110) return 1;   // green
  if (b > 150 && r < 100 && g < 130) return 2;  // blue
  if (r > 150 && g > 150 && b < 90) return 3;   // yellow
  if (r > 150 && b > 150 && g < 90) return 4;   // magenta
  return -1;
}

struct ColourBlob {
  int count = 0;
  double row = 0.0;  // centroid
  double col = 0.0;
};

ColourBlob findColour(const Image& image, int colour) {
  ColourBlob blob;
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      if (pixelColour(&image.rgb[3 * (r * image.width + c)]) == colour) {
        ++blob.count;
        blob.row += r;
        blob.col += c;
      }
    }
  }
  if (blob.count > 0) {
    blob.row /= blob.count;
    blob.col /= blob.count;
  }
  return blob;
}

// Where the top-down camera (see point_mass.xml) shows a point on
// an object's top face (z = 0.022 m): image x right = world x, image up = world y.
void expectedPixel(const Vec2& p, int size, double* row, double* col) {
  const double half_extent =
      (pm::CAMERA_HEIGHT - 0.022) * std::tan(0.5 * pm::CAMERA_FOVY_DEG * M_PI / 180.0);
  *col = (p.x / half_extent + 1.0) * 0.5 * size - 0.5;
  *row = (1.0 - p.y / half_extent) * 0.5 * size - 0.5;
}

// ---- config and factories (no GL) ----

TEST(EnvConfig, DefaultsAreValid) { EXPECT_NO_THROW(EnvConfig().validate()); }

TEST(EnvConfig, RejectsBadFields) {
  auto expectInvalid = [](EnvConfig c) { EXPECT_THROW(c.validate(), ConfigError); };
  EnvConfig c;
  c.image_size = 15;
  expectInvalid(c);
  c = EnvConfig();
  c.image_size = 513;
  expectInvalid(c);
  c = EnvConfig();
  c.max_steps = 0;
  expectInvalid(c);
  c = EnvConfig();
  c.frame_skip = 0;
  expectInvalid(c);
  c = EnvConfig();
  c.success_hold_steps = 0;
  expectInvalid(c);
  c.success_hold_steps = c.max_steps + 1;
  expectInvalid(c);
  try {
    c.validate();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("success_hold_steps"), std::string::npos) << e.what();
  }
  c.success_hold_steps = c.max_steps;
  EXPECT_NO_THROW(c.validate());
  c = EnvConfig();
  c.render_backend = "glx";
  expectInvalid(c);
  c = EnvConfig();
  c.env = "cartpole";
  expectInvalid(c);
  c = EnvConfig();
  c.image_size = 16;
  EXPECT_NO_THROW(c.validate());
  c.image_size = 512;
  EXPECT_NO_THROW(c.validate());
}

TEST(Factories, UnknownEnvNamesThrowConfigError) {
  EnvConfig c;
  c.env = "cartpole";
  try {
    makeEnv(c);
    FAIL() << "makeEnv accepted an unknown env";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown env 'cartpole': expected pointmass, pinpad or scene");
  }
  c.env = "scene";  // a scene env needs its file
  EXPECT_THROW(makeEnv(c), ConfigError);
  EXPECT_THROW(makeExpert("cartpole"), ConfigError);
  EXPECT_NE(makeExpert("pointmass"), nullptr);
  EXPECT_NE(makeExpert("pinpad"), nullptr);
}

TEST(PointMassEnv, MissingModelThrowsRenderError) {
  EnvConfig c = pointMassConfig();
  c.model_path = "/nonexistent/point_mass.xml";
  EXPECT_THROW(PointMassEnv env(c), RenderError);
}

TEST(PointMassObjects, NamesAndIds) {
  EXPECT_EQ(pm::NUM_TASKS, 10);
  EXPECT_EQ(pm::objectName(0), "red cube");
  EXPECT_EQ(pm::objectName(4), "magenta cube");
  EXPECT_EQ(pm::objectName(5), "red cylinder");
  EXPECT_EQ(pm::objectName(7), "blue cylinder");
  EXPECT_EQ(pm::objectId(1, 3), 8);
  EXPECT_EQ(pm::objectShape(8), 1);
  EXPECT_EQ(pm::objectColour(8), 3);
  EXPECT_THROW(pm::objectName(10), UnknownTaskError);
}

// ---- environment ----

TEST(PointMassEnv, InterfaceAndSizes) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  EXPECT_EQ(env->name(), "pointmass");
  EXPECT_EQ(env->numTasks(), 10);
  EXPECT_EQ(env->actionType(), ActionType::Continuous);
  EXPECT_EQ(env->actionDim(), 2);
  EXPECT_EQ(env->maxSteps(), EnvConfig().max_steps);
  EXPECT_EQ(env->imageWidth(), 64);
  EXPECT_EQ(env->imageHeight(), 64);
  EXPECT_EQ(env->taskName(0), "go to the red cube");
  EXPECT_EQ(env->taskName(9), "go to the magenta cylinder");
  const std::string backend = static_cast<PointMassEnv&>(*env).renderBackend();
  EXPECT_TRUE(backend == "egl" || backend == "osmesa") << backend;
}

TEST(PointMassEnv, NoEpisodeBeforeReset) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  EXPECT_TRUE(env->done());
  EXPECT_EQ(env->step(Action::makeContinuous(0.f, 0.f)), ActionCheck::Rejected);
  const Image& image = env->image();
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 64);
  EXPECT_EQ(image.rgb.size(), 64u * 64u * 3u);
}

TEST(PointMassEnv, ResetStepAndImage) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  env->reset(3, 42);
  EnvState s = env->state();
  EXPECT_EQ(s.task_id, 3);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.step, 0);
  EXPECT_FALSE(s.done);
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.agent_velocity.x, 0.0);
  EXPECT_EQ(s.agent_velocity.y, 0.0);
  ASSERT_EQ(s.object_positions.size(), 2u);
  ASSERT_EQ(s.object_ids.size(), 2u);
  EXPECT_EQ(s.object_ids[0], 3);
  EXPECT_TRUE(s.pads_pressed.empty());

  const Image& image = env->image();
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 64);
  ASSERT_EQ(image.rgb.size(), 64u * 64u * 3u);

  EXPECT_EQ(env->step(Action::makeContinuous(0.5f, -0.5f)), ActionCheck::Applied);
  s = env->state();
  EXPECT_EQ(s.step, 1);
  EXPECT_GT(s.agent_velocity.x, 0.0);
  EXPECT_LT(s.agent_velocity.y, 0.0);
  EXPECT_EQ(env->image().rgb.size(), 64u * 64u * 3u);
}

TEST(PointMassEnv, ImageSizeFollowsConfig) {
  EnvConfig c = pointMassConfig();
  c.image_size = 32;
  MAKE_ENV_OR_SKIP(env, c);
  env->reset(0, 1);
  EXPECT_EQ(env->imageWidth(), 32);
  EXPECT_EQ(env->image().width, 32);
  EXPECT_EQ(env->image().height, 32);
  EXPECT_EQ(env->image().rgb.size(), 32u * 32u * 3u);
}

TEST(PointMassEnv, ShadowsOptionRenders) {
  MAKE_ENV_OR_SKIP(plain, pointMassConfig());
  EnvConfig c = pointMassConfig();
  c.shadows = true;
  MAKE_ENV_OR_SKIP(shadowed, c);
  plain->reset(2, 9);
  shadowed->reset(2, 9);
  expectSameState(plain->state(), shadowed->state());
  EXPECT_EQ(shadowed->image().rgb.size(), plain->image().rgb.size());
  EXPECT_NE(shadowed->image().rgb, plain->image().rgb);  // the agent casts a shadow
}

TEST(PointMassEnv, DeterministicForSameSeedTaskAndActions) {
  MAKE_ENV_OR_SKIP(a, pointMassConfig());
  MAKE_ENV_OR_SKIP(b, pointMassConfig());
  a->reset(7, 1234);
  b->reset(7, 1234);
  expectSameState(a->state(), b->state());
  EXPECT_EQ(a->image().rgb, b->image().rgb);
  for (int i = 0; i < a->maxSteps(); ++i) {
    const float fx = std::sin(0.3f * i), fy = std::cos(0.2f * i);
    ASSERT_EQ(a->step(Action::makeContinuous(fx, fy)), b->step(Action::makeContinuous(fx, fy)));
    // b renders only every third step: lazy rendering must not change the physics.
    if (i % 3 == 0) {
      ASSERT_EQ(a->image().rgb, b->image().rgb) << "step " << i;
    }
    expectSameState(a->state(), b->state());
  }
  EXPECT_EQ(a->image().rgb, b->image().rgb);

  // Resetting the same env again replays the episode exactly.
  const EnvState first_end = a->state();
  const std::vector<std::uint8_t> first_image = a->image().rgb;
  a->reset(7, 1234);
  for (int i = 0; i < a->maxSteps(); ++i) {
    a->step(Action::makeContinuous(std::sin(0.3f * i), std::cos(0.2f * i)));
  }
  expectSameState(a->state(), first_end);
  EXPECT_EQ(a->image().rgb, first_image);
}

TEST(PointMassEnv, DifferentSeedsDiffer) {
  MAKE_ENV_OR_SKIP(a, pointMassConfig());
  MAKE_ENV_OR_SKIP(b, pointMassConfig());
  a->reset(2, 1);
  b->reset(2, 2);
  const EnvState sa = a->state(), sb = b->state();
  EXPECT_NE(sa.agent_position.x, sb.agent_position.x);
  EXPECT_NE(sa.object_positions[0].x, sb.object_positions[0].x);
  EXPECT_NE(a->image().rgb, b->image().rgb);
}

TEST(PointMassEnv, UnknownTaskThrowsAndKeepsTheEpisode) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  env->reset(4, 99);
  env->step(Action::makeContinuous(0.2f, 0.1f));
  const EnvState before = env->state();
  const std::vector<std::uint8_t> image_before = env->image().rgb;
  EXPECT_THROW(env->reset(10, 5), UnknownTaskError);
  EXPECT_THROW(env->reset(-1, 5), UnknownTaskError);
  EXPECT_THROW(env->taskName(10), UnknownTaskError);
  expectSameState(env->state(), before);
  EXPECT_EQ(env->image().rgb, image_before);
  EXPECT_EQ(env->step(Action::makeContinuous(0.2f, 0.1f)), ActionCheck::Applied);
  EXPECT_EQ(env->state().step, 2);
}

TEST(PointMassEnv, InvalidActionsAreRejectedWithoutAdvancing) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  env->reset(1, 7);
  env->step(Action::makeContinuous(0.3f, 0.3f));
  const EnvState before = env->state();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();

  EXPECT_EQ(env->step(Action::makeContinuous(nan, 0.f)), ActionCheck::Rejected);
  EXPECT_EQ(env->step(Action::makeContinuous(0.f, inf)), ActionCheck::Rejected);
  EXPECT_EQ(env->step(Action::makeContinuous(-inf, 0.f)), ActionCheck::Rejected);
  Action wrong_dim = Action::makeContinuous(0.f, 0.f);
  wrong_dim.continuous.push_back(0.f);
  EXPECT_EQ(env->step(wrong_dim), ActionCheck::Rejected);
  wrong_dim.continuous = {0.f};
  EXPECT_EQ(env->step(wrong_dim), ActionCheck::Rejected);
  wrong_dim.continuous.clear();
  EXPECT_EQ(env->step(wrong_dim), ActionCheck::Rejected);
  EXPECT_EQ(env->step(Action::makeDiscrete(1)), ActionCheck::Rejected);

  expectSameState(env->state(), before);
}

TEST(PointMassEnv, OutOfRangeActionsAreClamped) {
  MAKE_ENV_OR_SKIP(a, pointMassConfig());
  MAKE_ENV_OR_SKIP(b, pointMassConfig());
  a->reset(0, 3);
  b->reset(0, 3);
  EXPECT_EQ(a->step(Action::makeContinuous(2.5f, -7.f)), ActionCheck::Clamped);
  EXPECT_EQ(b->step(Action::makeContinuous(1.f, -1.f)), ActionCheck::Applied);
  expectSameState(a->state(), b->state());
  EXPECT_EQ(a->step(Action::makeContinuous(0.f, 1.0001f)), ActionCheck::Clamped);
  EXPECT_EQ(a->state().step, 2);
}

TEST(PointMassEnv, FixedEpisodeLengthThenRejects) {
  EnvConfig c = pointMassConfig();
  c.max_steps = 12;
  MAKE_ENV_OR_SKIP(env, c);
  EXPECT_EQ(env->maxSteps(), 12);
  env->reset(5, 11);
  for (int i = 0; i < 12; ++i) {
    ASSERT_FALSE(env->done()) << "step " << i;
    EXPECT_EQ(env->step(Action::makeContinuous(0.f, 0.f)), ActionCheck::Applied);
  }
  EXPECT_TRUE(env->done());
  EXPECT_EQ(env->state().step, 12);
  const EnvState end = env->state();
  EXPECT_EQ(env->step(Action::makeContinuous(0.f, 0.f)), ActionCheck::Rejected);
  expectSameState(env->state(), end);
  // A new reset starts a fresh episode.
  env->reset(5, 12);
  EXPECT_FALSE(env->done());
  EXPECT_EQ(env->state().step, 0);
}

TEST(PointMassEnv, LayoutOverManySeeds) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  std::set<int> distractors_of_task0;
  for (std::uint32_t seed = 0; seed < 500; ++seed) {
    const int task = static_cast<int>(seed % pm::NUM_TASKS);
    env->reset(task, seed);
    const EnvState s = env->state();
    ASSERT_EQ(s.object_ids.size(), 2u);
    const int target = s.object_ids[0], distractor = s.object_ids[1];
    EXPECT_EQ(target, task);
    ASSERT_GE(distractor, 0);
    ASSERT_LT(distractor, pm::NUM_OBJECTS);
    EXPECT_NE(pm::objectShape(distractor), pm::objectShape(target)) << "seed " << seed;
    EXPECT_NE(pm::objectColour(distractor), pm::objectColour(target)) << "seed " << seed;
    if (task == 0) distractors_of_task0.insert(distractor);
    // Everything on the floor and apart.
    const double inner = pm::ARENA_HALF_SIZE - pm::OBJECT_RADIUS;
    for (const Vec2& p : s.object_positions) {
      EXPECT_LE(std::fabs(p.x), inner);
      EXPECT_LE(std::fabs(p.y), inner);
    }
    EXPECT_LE(std::fabs(s.agent_position.x), pm::ARENA_HALF_SIZE - 0.06);
    EXPECT_LE(std::fabs(s.agent_position.y), pm::ARENA_HALF_SIZE - 0.06);
    EXPECT_GT(distance(s.object_positions[0], s.object_positions[1]), 2 * pm::OBJECT_RADIUS);
    EXPECT_GT(distance(s.agent_position, s.object_positions[0]), 2 * pm::OBJECT_RADIUS);
    EXPECT_GT(distance(s.agent_position, s.object_positions[1]), 2 * pm::OBJECT_RADIUS);
  }
  // Red cube: the distractor is a cylinder of any of the four other colours.
  EXPECT_EQ(distractors_of_task0, (std::set<int>{6, 7, 8, 9}));
}

TEST(PointMassEnv, ImageShowsTargetAndDistractorWhereTheyAre) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  for (int task = 0; task < pm::NUM_TASKS; ++task) {
    env->reset(task, 100 + task);
    const EnvState s = env->state();
    const Image& image = env->image();
    for (int k = 0; k < 2; ++k) {
      const int colour = pm::objectColour(s.object_ids[k]);
      const ColourBlob blob = findColour(image, colour);
      EXPECT_GE(blob.count, 12) << "task " << task << " object " << k << " colour "
                                << pm::colourName(colour);
      double row = 0, col = 0;
      expectedPixel(s.object_positions[k], image.width, &row, &col);
      EXPECT_NEAR(blob.row, row, 1.5) << "task " << task << " object " << k;
      EXPECT_NEAR(blob.col, col, 1.5) << "task " << task << " object " << k;
    }
    // No other object colour anywhere.
    for (int colour = 0; colour < pm::NUM_COLOURS; ++colour) {
      if (colour == pm::objectColour(s.object_ids[0]) ||
          colour == pm::objectColour(s.object_ids[1])) {
        continue;
      }
      EXPECT_LE(findColour(image, colour).count, 1) << "task " << task << " colour " << colour;
    }
  }
}

TEST(PointMassEnv, CylindersCoverLessThanCubes) {
  // Only the chosen shape is drawn: a disc of radius r covers pi/4 of the square of side 2r.
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  for (int colour = 0; colour < pm::NUM_COLOURS; ++colour) {
    int cube = 0, cylinder = 0;
    for (std::uint32_t seed = 0; seed < 8; ++seed) {
      env->reset(pm::objectId(0, colour), seed);
      cube += findColour(env->image(), colour).count;
      env->reset(pm::objectId(1, colour), seed);
      cylinder += findColour(env->image(), colour).count;
    }
    const double ratio = static_cast<double>(cylinder) / cube;
    EXPECT_GT(ratio, 0.6) << pm::colourName(colour);
    EXPECT_LT(ratio, 0.92) << pm::colourName(colour);
  }
}

TEST(PointMassEnv, ImageFollowsTheAgent) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  env->reset(0, 5);
  const std::vector<std::uint8_t> first = env->image().rgb;
  EXPECT_EQ(env->image().rgb, first);  // no step, same frame
  const Vec2 start = env->state().agent_position;
  const float fx = start.x > 0 ? -1.f : 1.f;
  for (int i = 0; i < 5; ++i) env->step(Action::makeContinuous(fx, 0.f));
  EXPECT_GT(std::fabs(env->state().agent_position.x - start.x), 0.1);
  EXPECT_NE(env->image().rgb, first);
}

TEST(PointMassEnv, WallsKeepTheAgentOnTheFloor) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  const float pushes[4][2] = {{1.f, 1.f}, {-1.f, 1.f}, {1.f, -1.f}, {-1.f, -1.f}};
  for (const auto& push : pushes) {
    env->reset(0, 8);
    while (!env->done()) env->step(Action::makeContinuous(push[0], push[1]));
    const Vec2 p = env->state().agent_position;
    EXPECT_LE(std::fabs(p.x), pm::ARENA_HALF_SIZE - 0.06 + 0.01);
    EXPECT_LE(std::fabs(p.y), pm::ARENA_HALF_SIZE - 0.06 + 0.01);
    EXPECT_GT(std::fabs(p.x), 0.8);  // it did get to the corner
  }
}

TEST(PointMassEnv, SuccessAfterHoldingOnTheTargetEndsTheEpisode) {
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  // Standing still: the agent starts away from the target, so this fails at the limit.
  env->reset(6, 21);
  while (!env->done()) env->step(Action::makeContinuous(0.f, 0.f));
  EXPECT_FALSE(env->success());
  EXPECT_EQ(env->state().step, env->maxSteps());

  // The expert: the episode ends with success right after the hold-th consecutive step on
  // the target, before the step limit.
  auto expert = makeExpert("pointmass");
  env->reset(6, 21);
  expert->reset(21);
  int on_target = 0;
  while (!env->done()) {
    EXPECT_FALSE(env->success());
    env->step(expert->act(env->state()));
    const EnvState s = env->state();
    on_target =
        distance(s.agent_position, s.object_positions[0]) <= pm::OBJECT_RADIUS ? on_target + 1 : 0;
  }
  EXPECT_TRUE(env->success());
  EXPECT_EQ(on_target, env->successHoldSteps());
  EXPECT_LT(env->state().step, env->maxSteps());
}

TEST(PointMassEnv, WithoutEndOnSuccessRunsToTheLimitAndKeepsTheSuccess) {
  EnvConfig c = pointMassConfig();
  c.end_on_success = false;
  MAKE_ENV_OR_SKIP(env, c);
  auto expert = makeExpert("pointmass");
  env->reset(6, 21);
  expert->reset(21);
  while (!env->done()) env->step(expert->act(env->state()));
  EXPECT_TRUE(env->success());
  EXPECT_EQ(env->state().step, env->maxSteps());
  // Met, then pushed off the target: still a success (the rule was met during the episode).
  env->reset(6, 21);
  expert->reset(21);
  while (!env->success()) env->step(expert->act(env->state()));
  while (!env->done()) env->step(Action::makeContinuous(1.f, 1.f));
  EXPECT_TRUE(env->success());
}

TEST(PointMassEnv, UsableFromAnotherThread) {
  // Created on this thread, driven from a worker: the GL context must follow the caller.
  MAKE_ENV_OR_SKIP(here, pointMassConfig());
  MAKE_ENV_OR_SKIP(there, pointMassConfig());
  here->reset(8, 31);
  here->image();  // the context was last used on this thread
  std::vector<std::uint8_t> worker_image;
  std::thread worker([&] {
    there->reset(8, 31);
    there->step(Action::makeContinuous(0.5f, 0.5f));
    worker_image = there->image().rgb;
  });
  worker.join();
  here->step(Action::makeContinuous(0.5f, 0.5f));
  EXPECT_EQ(here->image().rgb, worker_image);
  // And back on this thread.
  there->step(Action::makeContinuous(0.5f, 0.5f));
  here->step(Action::makeContinuous(0.5f, 0.5f));
  EXPECT_EQ(here->image().rgb, there->image().rgb);
}

TEST(PointMassEnv, OneRenderBackendPerProcess) {
  // MuJoCo 2.2 binds its GL functions once per process, so the other backend is refused.
  MAKE_ENV_OR_SKIP(env, pointMassConfig());
  const std::string used = static_cast<PointMassEnv&>(*env).renderBackend();
  EnvConfig other = pointMassConfig();
  other.render_backend = used == "egl" ? "osmesa" : "egl";
  EXPECT_THROW(makeEnv(other), RenderError);
  EnvConfig same = pointMassConfig();
  same.render_backend = used;
  EXPECT_NO_THROW(makeEnv(same));
}

}  // namespace
}  // namespace ssosil_sim
