// Unit tests of scene task files: what a file says, and the errors for files that are wrong.

#include <gtest/gtest.h>

#include <string>

#include "scene_files.h"
#include "ssosil_sim/errors.h"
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

// The message of the ConfigError that loading `text` throws ("" if it loads).
std::string errorOf(const std::string& text, std::string* path = nullptr) {
  TempDir dir;
  const std::string file = dir.write("task.yaml", text);
  if (path) *path = file;
  try {
    loadSceneSpec(file);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneSpec, ReacherSaysWhatItsFileSays) {
  const SceneSpec s = loadSceneSpec(test::reacherScene());
  EXPECT_EQ(s.name, "reacher");
  EXPECT_EQ(s.model_path, std::string(SSOSIL_SIM_SOURCE_DIR) + "/scenes/../models/reacher.xml");
  EXPECT_EQ(s.camera, "top");
  EXPECT_EQ(s.image_width, 64);
  EXPECT_TRUE(s.actuators.empty());
  EXPECT_TRUE(s.effectorVelocity());
  EXPECT_EQ(s.effector_velocity_axes, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(s.effector_velocity_max, 0.4);
  EXPECT_EQ(s.commandDim(), 2);
  EXPECT_FALSE(s.discrete());
  EXPECT_EQ(s.step_limit, 50);
  EXPECT_EQ(s.success_hold_steps, 10);
  EXPECT_TRUE(s.success_axes[0] && s.success_axes[1] && !s.success_axes[2]);
  EXPECT_TRUE(s.objects.polar);
  EXPECT_DOUBLE_EQ(s.objects.radius.lo, 0.1);
  EXPECT_DOUBLE_EQ(s.objects.radius.hi, 0.18);
  EXPECT_DOUBLE_EQ(s.objects.gap, 0.14);
  EXPECT_DOUBLE_EQ(s.effector_gap, 0.1);
  EXPECT_EQ(s.objects.bodies.size(), 3u);
  ASSERT_EQ(s.numKinds(), 12);
  EXPECT_EQ(s.kindName(0), "red box");
  EXPECT_EQ(s.kindName(5), "green disc");
  ASSERT_EQ(s.tasks.size(), 12u);
  for (int t = 0; t < 12; ++t) {
    ASSERT_EQ(s.tasks[t].goals.size(), 1u);
    const int kind = s.tasks[t].goals[0].kind;
    // Every task reaches the object its name says.
    EXPECT_EQ(s.tasks[t].name, "reach_" + replaced(s.kindName(kind), " ", "_"));
  }
}

TEST(SceneSpec, UnknownKeysAreNamedWithTheFile) {
  std::string path;
  const std::string e = errorOf(replaced(reacherText(), "step_limit: 50", "step_limt: 50"), &path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("step_limt: unknown key"), std::string::npos) << e;
  EXPECT_NE(errorOf(replaced(reacherText(), "radius: 0.04,", "radius: 0.04, hold: 3,"))
                .find("success.hold: unknown key"),
            std::string::npos);
}

TEST(SceneSpec, ATaskWithoutAGoalIsNamed) {
  const std::string e =
      errorOf(replaced(reacherText(), "{name: reach_blue_box, goal: [{object: blue box}]}",
                       "{name: reach_blue_box}"));
  EXPECT_NE(e.find("tasks[2] (reach_blue_box): has no goal"), std::string::npos) << e;
}

TEST(SceneSpec, TwoTasksOfOneNameAreRefused) {
  const std::string e =
      errorOf(replaced(reacherText(), "name: reach_green_box", "name: reach_red_box"));
  EXPECT_NE(e.find("tasks[1]: task 'reach_red_box' is named twice"), std::string::npos) << e;
}

TEST(SceneSpec, AnObjectKindOutsideThePaletteIsNamed) {
  const std::string e = errorOf(replaced(reacherText(), "object: red box", "object: pink box"));
  EXPECT_NE(e.find("tasks[0].goal[0].object: no object kind 'pink box'"), std::string::npos) << e;
}

TEST(SceneSpec, BadValuesAreNamed) {
  EXPECT_NE(errorOf(replaced(reacherText(), "width: 64", "width: 8")).find("camera.width"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(reacherText(), "elbow: [0.3, 2.5]", "elbow: [2.5, 0.3]"))
                .find("reset.joints.elbow: must be [lo, hi]"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(reacherText(), "hold_steps: 10", "hold_steps: 80"))
                .find("success.hold_steps"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(reacherText(), "red: [0.90, 0.10, 0.10, 1]", "red: [0.9, 0.1]"))
                .find("objects.colours.red: must be [r, g, b, a]"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(reacherText(), "name: reacher", "name: pointmass")).find("built-in"),
            std::string::npos);
  EXPECT_NE(errorOf(replaced(reacherText(), "step_limit: 50", "step_limit: many"))
                .find("step_limit: 'many' is not a whole number"),
            std::string::npos);
}

TEST(SceneSpec, DiscreteMovesMatchTheActionDimensions) {
  const std::string velocity = "effector_velocity: {axes: [x, y], max: 0.4}";
  const std::string moves = velocity +
                            "\n  moves:\n    - {name: stop, ctrl: [0, 0]}\n"
                            "    - {name: right, ctrl: [1, 0]}";
  TempDir dir;
  const SceneSpec s = loadSceneSpec(dir.write("t.yaml", replaced(reacherText(), velocity, moves)));
  EXPECT_TRUE(s.discrete());
  EXPECT_EQ(s.move_names, (std::vector<std::string>{"stop", "right"}));
  std::string e =
      errorOf(replaced(reacherText(), velocity, replaced(moves, "ctrl: [1, 0]", "ctrl: [1]")));
  EXPECT_NE(e.find("action.moves[1].ctrl: has 1 values for 2 velocity axes"), std::string::npos)
      << e;
  const std::string actuators = "actuators: [force_x, force_y]";
  e = errorOf(replaced(test::pointmassSceneText(), actuators,
                       actuators + "\n  moves:\n    - {name: stop, ctrl: [0, 0]}\n"
                                   "    - {name: right, ctrl: [1]}"));
  EXPECT_NE(e.find("action.moves[1].ctrl: has 1 values for 2 actuators"), std::string::npos) << e;
}

TEST(SceneSpec, AnActionIsActuatorsOrAnEffectorVelocity) {
  const std::string velocity = "effector_velocity: {axes: [x, y], max: 0.4}";
  std::string e =
      errorOf(replaced(reacherText(), velocity, velocity + "\n  actuators: [shoulder, elbow]"));
  EXPECT_NE(e.find("action: needs exactly one of actuators and effector_velocity"),
            std::string::npos)
      << e;
  e = errorOf(replaced(reacherText(), "axes: [x, y], max", "axes: [x, w], max"));
  EXPECT_NE(e.find("action.effector_velocity.axes: 'w' is not x, y or z"), std::string::npos) << e;
  e = errorOf(replaced(reacherText(), "axes: [x, y], max", "axes: [x, x], max"));
  EXPECT_NE(e.find("'x' is named twice"), std::string::npos) << e;
  e = errorOf(replaced(reacherText(), "max: 0.4}", "max: 0}"));
  EXPECT_NE(e.find("action.effector_velocity.max: must be > 0"), std::string::npos) << e;
  e = errorOf(replaced(reacherText(), "max: 0.4}", "max: 0.4, gain: 2}"));
  EXPECT_NE(e.find("gain"), std::string::npos) << e;
}

TEST(SceneSpec, MissingOrBrokenFilesAreNamed) {
  EXPECT_NE(errorOf("name: [unclosed").find("not valid YAML"), std::string::npos);
  try {
    loadSceneSpec("/nonexistent/task.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/task.yaml: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace ssosil_sim
