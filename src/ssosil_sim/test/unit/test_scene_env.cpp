// Unit tests of scene environments (the shipped reacher and variants of its file) and of the
// generic expert. Tests that render skip (GTEST_SKIP) when no headless GL context exists.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "make_env_or_skip.h"
#include "scene_files.h"
#include "ssosil_sim/env.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/expert.h"
#include "ssosil_sim/scene_env.h"
#include "ssosil_sim/scene_spec.h"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

namespace ssosil_sim {
namespace {

using test::reacherText;
using test::replaced;
using test::TempDir;

EnvConfig sceneConfig(const std::string& scene) {
  EnvConfig config;
  config.env = "scene";
  config.scene = scene;
  return config;
}

// Runs one episode with the scene's expert; returns whether it succeeded.
bool runExpertEpisode(Env& env, Expert& expert, int task, std::uint32_t seed) {
  env.reset(task, seed);
  expert.reset(seed);
  while (!env.done()) env.step(expert.act(env.state()));
  return env.success();
}

// The message of the ConfigError that building an env of `text` throws ("" if none).
std::string errorOf(const std::string& text, std::string* path = nullptr) {
  TempDir dir;
  const std::string file = dir.write("task.yaml", text);
  if (path) *path = file;
  try {
    makeEnv(sceneConfig(file));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneEnv, ReacherDescribesItself) {
  MAKE_ENV_OR_SKIP(env, sceneConfig(test::reacherScene()));
  EXPECT_EQ(env->name(), "reacher");
  EXPECT_EQ(env->numTasks(), 12);
  EXPECT_EQ(env->taskName(4), "reach_red_disc");
  EXPECT_THROW(env->taskName(12), UnknownTaskError);
  EXPECT_EQ(env->actionType(), ActionType::Continuous);
  EXPECT_EQ(env->actionDim(), 2);
  EXPECT_EQ(env->maxSteps(), 50);
  EXPECT_EQ(env->successHoldSteps(), 10);
  EXPECT_DOUBLE_EQ(env->successRadius(), 0.04);
  EXPECT_DOUBLE_EQ(env->stepSeconds(), 0.05);
  EXPECT_EQ(env->imageWidth(), 64);
  EXPECT_EQ(env->imageHeight(), 64);
  const auto& scene = dynamic_cast<const SceneEnv&>(*env);
  EXPECT_EQ(scene.taskId("reach_blue_bar"), 10);
  EXPECT_THROW(scene.taskId("reach_pink_box"), UnknownTaskError);
}

TEST(SceneEnv, NoEpisodeBeforeTheFirstReset) {
  MAKE_ENV_OR_SKIP(env, sceneConfig(test::reacherScene()));
  EXPECT_TRUE(env->done());
  EXPECT_EQ(env->step(Action::makeContinuous(0.1f, 0.1f)), ActionCheck::Rejected);
  EXPECT_THROW(env->reset(-1, 0), UnknownTaskError);
}

TEST(SceneEnv, ResetsBitExactlyBySeed) {
  MAKE_ENV_OR_SKIP(a, sceneConfig(test::reacherScene()));
  MAKE_ENV_OR_SKIP(b, sceneConfig(test::reacherScene()));
  for (std::uint32_t seed : {0u, 7u, 123456u}) {
    a->reset(3, seed);
    b->reset(0, seed + 1);  // something else first: nothing may leak into the next episode
    b->reset(3, seed);
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(a->image().rgb, b->image().rgb);
      const EnvState sa = a->state(), sb = b->state();
      EXPECT_EQ(sa.joint_positions, sb.joint_positions);
      EXPECT_EQ(sa.object_ids, sb.object_ids);
      EXPECT_EQ(sa.agent_position.x, sb.agent_position.x);
      a->step(Action::makeContinuous(0.5f, -0.3f));
      b->step(Action::makeContinuous(0.5f, -0.3f));
    }
  }
  a->reset(3, 1);
  const std::vector<std::uint8_t> first = a->image().rgb;
  a->reset(3, 2);
  EXPECT_NE(a->image().rgb, first);
}

TEST(SceneEnv, ObjectsLieWhereTheFileSaysAndShowDistinctKinds) {
  MAKE_ENV_OR_SKIP(env, sceneConfig(test::reacherScene()));
  const SceneSpec& spec = dynamic_cast<const SceneEnv&>(*env).spec();
  for (std::uint32_t seed = 0; seed < 100; ++seed) {
    const int task = static_cast<int>(seed % 12);
    env->reset(task, seed);
    const EnvState s = env->state();
    ASSERT_EQ(s.object_positions.size(), 3u);
    // The task's object is object 0; the others show other kinds.
    EXPECT_EQ(s.object_ids[0], spec.tasks[task].goals[0].kind);
    EXPECT_EQ(std::set<int>(s.object_ids.begin(), s.object_ids.end()).size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const double r = std::hypot(s.object_positions[i].x, s.object_positions[i].y);
      EXPECT_GE(r, spec.objects.radius.lo - 1e-12);
      EXPECT_LE(r, spec.objects.radius.hi + 1e-12);
      for (std::size_t j = i + 1; j < 3; ++j)
        EXPECT_GE(std::hypot(s.object_positions[i].x - s.object_positions[j].x,
                             s.object_positions[i].y - s.object_positions[j].y),
                  spec.objects.gap);
      EXPECT_GE(std::hypot(s.agent_position.x - s.object_positions[i].x,
                           s.agent_position.y - s.object_positions[i].y),
                spec.effector_gap);
    }
    EXPECT_EQ(s.goal_position.x, s.object_positions[0].x);
    EXPECT_EQ(s.goal_position.y, s.object_positions[0].y);
  }
}

// Pixels within `tol` of an rgba colour of the palette (top faces render at their rgba).
int pixelsOfColour(const Image& image, const std::array<float, 4>& rgba, int tol = 12) {
  int n = 0;
  for (std::size_t p = 0; p + 2 < image.rgb.size(); p += 3) {
    bool close = true;
    for (int c = 0; c < 3; ++c)
      close = close && std::abs(int(image.rgb[p + c]) - int(std::lround(rgba[c] * 255))) <= tol;
    n += close;
  }
  return n;
}

TEST(SceneEnv, RendersEachObjectInItsPaletteColourAtItsPlace) {
  MAKE_ENV_OR_SKIP(env, sceneConfig(test::reacherScene()));
  const SceneSpec& spec = dynamic_cast<const SceneEnv&>(*env).spec();
  for (std::uint32_t seed = 0; seed < 20; ++seed) {
    env->reset(static_cast<int>(seed % 12), seed);
    const EnvState s = env->state();
    const Image& image = env->image();
    std::set<int> shown;
    for (std::size_t i = 0; i < 3; ++i) {
      const int colour = spec.kindColour(s.object_ids[i]);
      shown.insert(colour);
      // Camera: at 0.6 m, 45 degrees: the top faces (z 0.008) span +-0.2452 m.
      const double half = (0.6 - 0.008) * std::tan(22.5 * M_PI / 180.0);
      const int col = static_cast<int>((s.object_positions[i].x / half + 1.0) * 0.5 * 64);
      const int row = static_cast<int>((1.0 - s.object_positions[i].y / half) * 0.5 * 64);
      // The object's colour is found next to its centre (the arm may cross the centre).
      int near = 0;
      for (int dr = -2; dr <= 2; ++dr)
        for (int dc = -2; dc <= 2; ++dc) {
          const int r = row + dr, c = col + dc;
          if (r < 0 || r >= 64 || c < 0 || c >= 64) continue;
          Image px;
          px.rgb.assign(image.rgb.begin() + 3 * (r * 64 + c),
                        image.rgb.begin() + 3 * (r * 64 + c) + 3);
          near += pixelsOfColour(px, spec.objects.colours[colour]);
        }
      EXPECT_GE(near, 10) << "seed " << seed << " object " << i;
    }
    // Colours of the palette not shown in this episode are nowhere in the image.
    for (int colour = 0; colour < 4; ++colour)
      if (!shown.count(colour)) {
        EXPECT_EQ(pixelsOfColour(image, spec.objects.colours[colour]), 0);
      }
  }
}

TEST(SceneEnv, MovesTheEffectorAtTheCommandedVelocityAndRejectsBadActions) {
  MAKE_ENV_OR_SKIP(env, sceneConfig(test::reacherScene()));
  env->reset(0, 5);
  EXPECT_EQ(env->step(Action::makeContinuous(0.2f, -0.2f)), ActionCheck::Applied);
  EXPECT_EQ(env->step(Action::makeContinuous(1.5f, 0.0f)), ActionCheck::Clamped);
  EXPECT_EQ(env->step(Action::makeContinuous(NAN, 0.0f)), ActionCheck::Rejected);
  EXPECT_EQ(env->step(Action::makeDiscrete(1)), ActionCheck::Rejected);
  Action three;
  three.continuous = {0.0f, 0.0f, 0.0f};
  EXPECT_EQ(env->step(three), ActionCheck::Rejected);
  EXPECT_EQ(env->state().step, 2);
  // Away from singular poses the fingertip moves as commanded: 0.5 x 0.4 m/s for 0.05 s
  // along -y, x and the joints' ranges kept.
  env->reset(0, 5);
  const Vec2 before = env->state().agent_position;
  env->step(Action::makeContinuous(0.0f, -0.5f));
  const Vec2 after = env->state().agent_position;
  EXPECT_NEAR(after.x - before.x, 0.0, 1e-3);
  EXPECT_NEAR(after.y - before.y, -0.01, 1e-3);
  for (int i = 0; i < 50 && !env->done(); ++i) env->step(Action::makeContinuous(1.0f, 1.0f));
  const double elbow = env->state().joint_positions[1];
  EXPECT_GE(elbow, 0.1);
  EXPECT_LE(elbow, 2.6);
}

// Held in one direction from many poses, the fingertip runs into the reach and elbow limits;
// a joint at its bound must not leave the others moving the fingertip against the command
// (a clamped solution did: at full reach "right" carried it 8 cm left).
TEST(SceneEnv, AtAJointLimitTheFingertipNeverMovesAgainstTheCommand) {
  MAKE_ENV_OR_SKIP(env, sceneConfig(test::reacherScene()));
  const std::vector<std::pair<float, float>> commands = {
      {1.f, 0.f}, {-1.f, 0.f}, {0.f, 1.f}, {0.f, -1.f}, {0.7f, 0.7f}};
  int at_limit = 0;
  for (std::uint32_t seed = 0; seed < 20; ++seed)
    for (const auto& [cx, cy] : commands) {
      env->reset(0, seed);
      for (int i = 0; i < 30 && !env->done(); ++i) {
        const Vec2 before = env->state().agent_position;
        env->step(Action::makeContinuous(cx, cy));
        const Vec2 after = env->state().agent_position;
        const double along = (after.x - before.x) * cx + (after.y - before.y) * cy;
        ASSERT_GE(along, -1e-6) << "seed " << seed << " command " << cx << "," << cy << " step "
                                << i;
        const double elbow = env->state().joint_positions[1];
        at_limit += elbow <= 0.1 + 1e-9 || elbow >= 2.6 - 1e-9;
      }
    }
  EXPECT_GT(at_limit, 0) << "no pose reached the elbow's limits: the test tried nothing";
}

TEST(SceneEnv, MapsActionsOntoTheActuators) {
  TempDir dir;
  const std::string file = dir.write("pm.yaml", test::pointmassSceneText());
  MAKE_ENV_OR_SKIP(env, sceneConfig(file));
  env->reset(0, 5);
  const Vec2 before = env->state().agent_position;
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(env->step(Action::makeContinuous(1.0f, 0.0f)), ActionCheck::Applied);
  EXPECT_GT(env->state().agent_position.x, before.x + 0.01);
  EXPECT_EQ(env->step(Action::makeContinuous(0.0f, 2.0f)), ActionCheck::Clamped);
}

TEST(SceneEnv, GenericExpertSucceedsOnAtLeast99PercentOf200Episodes) {
  MAKE_ENV_OR_SKIP(env, sceneConfig(test::reacherScene()));
  std::unique_ptr<Expert> expert = makeExpert("reacher", test::reacherScene());
  int successes = 0;
  for (std::uint32_t seed = 0; seed < 240; ++seed)
    successes += runExpertEpisode(*env, *expert, static_cast<int>(seed % 12), 1000 + seed);
  EXPECT_GE(successes, 238) << successes << " of 240";
}

TEST(SceneEnv, GoalsInOrder) {
  TempDir dir;
  const std::string file = dir.write(
      "seq.yaml",
      replaced(replaced(reacherText(), "{name: reach_red_box, goal: [{object: red box}]}",
                        "{name: red_then_blue, goal: [{object: red box}, {object: blue disc}]}"),
               "step_limit: 50", "step_limit: 80"));
  MAKE_ENV_OR_SKIP(env, sceneConfig(file));
  std::unique_ptr<Expert> expert = makeExpert("reacher", file);
  int successes = 0;
  for (std::uint32_t seed = 0; seed < 20; ++seed) {
    env->reset(0, seed);
    expert->reset(seed);
    const EnvState start = env->state();
    EXPECT_EQ(start.object_ids[0], 0);  // red box
    EXPECT_EQ(start.object_ids[1], 6);  // blue disc
    bool saw_second_goal = false;
    while (!env->done()) {
      env->step(expert->act(env->state()));
      const EnvState s = env->state();
      if (s.goals_reached >= 1 && !s.success) {
        saw_second_goal = true;
        EXPECT_EQ(s.goal_position.x, s.object_positions[1].x);
      }
    }
    successes += env->success();
    EXPECT_TRUE(saw_second_goal);
    if (env->success()) {
      EXPECT_EQ(env->state().goals_reached, 2);
    }
  }
  EXPECT_GE(successes, 19);
}

// The built-in pointmass as a scene file: the same episodes, image for image and action for
// action, with the generic expert in place of the built-in one.
TEST(SceneEnv, ThePointmassSceneFileReplaysTheBuiltInPointmass) {
  const std::string file = std::string(SSOSIL_SIM_SOURCE_DIR) + "/scenes/pointmass_scene.yaml";
  EnvConfig builtin_config;
  builtin_config.env = "pointmass";
  MAKE_ENV_OR_SKIP(builtin, builtin_config);
  MAKE_ENV_OR_SKIP(scene, sceneConfig(file));
  std::unique_ptr<Expert> builtin_expert = makeExpert("pointmass");
  std::unique_ptr<Expert> scene_expert = makeExpert("pointmass_scene", file);
  int steps = 0, successes = 0;
  for (std::uint32_t seed = 0; seed < 30; ++seed) {
    const int task = static_cast<int>(seed % 10);
    EXPECT_EQ(scene->taskName(task), builtin->taskName(task));
    builtin->reset(task, seed);
    scene->reset(task, seed);
    builtin_expert->reset(seed);
    scene_expert->reset(seed);
    while (!builtin->done()) {
      ASSERT_FALSE(scene->done()) << "seed " << seed << " step " << steps;
      ASSERT_EQ(builtin->image().rgb, scene->image().rgb) << "seed " << seed;
      const Action a = builtin_expert->act(builtin->state());
      const Action b = scene_expert->act(scene->state());
      ASSERT_EQ(a.continuous, b.continuous) << "seed " << seed;
      builtin->step(a);
      scene->step(b);
      ++steps;
    }
    EXPECT_TRUE(scene->done());
    EXPECT_EQ(builtin->success(), scene->success());
    successes += scene->success();
  }
  EXPECT_GT(steps, 300);
  EXPECT_GE(successes, 29);
}

TEST(SceneEnv, ModelProblemsNameTheFileAndTheItem) {
  std::string path;
  std::string e = errorOf(replaced(reacherText(), "name: top,", "name: overhead,"), &path);
  EXPECT_NE(e.find(path + ": camera.name: the model"), std::string::npos) << e;
  EXPECT_NE(e.find("has no camera 'overhead'"), std::string::npos) << e;
  e = errorOf(replaced(reacherText(), "effector: fingertip", "effector: thumb"));
  EXPECT_NE(e.find("effector: the model"), std::string::npos) << e;
  EXPECT_NE(e.find("no site 'thumb'"), std::string::npos) << e;
  e = errorOf(replaced(test::pointmassSceneText(), "actuators: [force_x, force_y]",
                       "actuators: [force_x, force_w]"));
  EXPECT_NE(e.find("action.actuators[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("no actuator 'force_w'"), std::string::npos) << e;
  e = errorOf(replaced(reacherText(), "bodies: [object_0, object_1, object_2]",
                       "bodies: [object_0, object_1, object_9]"));
  EXPECT_NE(e.find("objects.bodies[2]"), std::string::npos) << e;
  e = errorOf(replaced(reacherText(), "bar: _bar", "bar: _rod"));
  EXPECT_NE(e.find("objects.shapes.bar"), std::string::npos) << e;
  EXPECT_NE(e.find("no geom 'object_0_rod'"), std::string::npos) << e;
  e = errorOf(replaced(reacherText(), "joints: {shoulder", "joints: {hip"));
  EXPECT_NE(e.find("reset.joints.hip"), std::string::npos) << e;
}

TEST(SceneEnv, AModelMuJoCoRefusesGivesItsMessageAndTheFile) {
  TempDir dir;
  const std::string model = dir.write("broken.xml", "<mujoco><worldbody><geom type='sphere'/>");
  std::string path;
  const std::string e =
      errorOf(replaced(reacherText(), "model: " + test::reacherModel(), "model: " + model), &path);
  EXPECT_NE(e.find(path + ": model: cannot load scene model '" + model + "'"), std::string::npos)
      << e;
  EXPECT_NE(e.find("XML parse error"), std::string::npos) << e;  // MuJoCo's own message
}

TEST(SceneEnv, TooFewKindsForTheOtherObjects) {
  const std::string e = errorOf(replaced(
      reacherText(), "gap: 0.14", "gap: 0.14\n  distractors_differ_in: [colour, shape]\n  "));
  // Red box: the objects that differ in colour and shape are 3 colours x 2 shapes: enough.
  EXPECT_EQ(e, "");
  const std::string few = replaced(
      replaced(reacherText(), "shapes: {box: _box, disc: _disc, bar: _bar}", "shapes: {box: _box}"),
      "gap: 0.14", "gap: 0.14\n  distractors_differ_in: [colour]");
  // One shape, four colours, three objects: fine; two more objects than kinds is not.
  std::string text = replaced(few, "    yellow: [0.95, 0.90, 0.10, 1]\n", "");
  text = replaced(text, "    blue: [0.15, 0.25, 0.95, 1]\n", "");
  // Tasks of removed kinds would be refused first; keep only red and green boxes.
  std::string tasks_only;
  const std::size_t at = text.find("tasks:");
  text = text.substr(0, at) + "tasks:\n  - {name: reach_red_box, goal: [{object: red box}]}\n";
  const std::string e2 = errorOf(text);
  EXPECT_NE(e2.find("tasks[0] (reach_red_box): too few object kinds"), std::string::npos) << e2;
}

}  // namespace
}  // namespace ssosil_sim
