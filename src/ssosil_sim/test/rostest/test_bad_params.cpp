// Node tests (run by bad_params.test): each node binary, started as a child process under the
// test's master with one bad private parameter, must exit non-zero on its own and say why.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include <ros/ros.h>
#include <ssosil_testing/node_test.h>

namespace ssosil_sim {
namespace {

using ssosil_testing::CommandRun;
using ssosil_testing::runCommand;

constexpr int TIMEOUT_EXIT = 124;  // what `timeout` returns when it had to stop the child

// Runs `rosrun ssosil_sim <args>`, bounded by `timeout` (TERM after 20 s, KILL 5 s later).
CommandRun runNode(const std::string& args) {
  const std::string command = "timeout -k 5 20 rosrun ssosil_sim " + args + " 2>&1";
  return runCommand(command);
}

// Expects the node to have failed on its own with a message containing `expected`.
void expectRefused(const CommandRun& run, const std::string& expected) {
  ASSERT_TRUE(run.exited()) << run.output;
  EXPECT_NE(run.exitCode(), TIMEOUT_EXIT) << "the node did not exit by itself:\n" << run.output;
  EXPECT_NE(run.exitCode(), 0) << run.output;
  EXPECT_NE(run.output.find(expected), std::string::npos) << "expected '" << expected << "' in:\n"
                                                          << run.output;
}

TEST(BadParams, SimNodeUnknownEnv) {
  const CommandRun run = runNode("sim_node __name:=bad_sim_env _env:=foo");
  expectRefused(run, "unknown env 'foo'");
}

TEST(BadParams, SimNodeSceneWithoutItsFile) {
  const CommandRun run = runNode("sim_node __name:=bad_sim_scene _env:=scene");
  expectRefused(run, "env scene needs a scene file");
}

// The task file's own error, naming the file and the item, ends the node before it offers
// anything.
TEST(BadParams, SimNodeSceneFileNamingACameraTheModelLacks) {
  const std::string dir = ::testing::TempDir();
  std::ifstream in(std::string(SSOSIL_SIM_SOURCE_DIR) + "/scenes/reacher.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("model: ../models/reacher.xml"), 28,
               "model: " + std::string(SSOSIL_SIM_SOURCE_DIR) + "/models/reacher.xml");
  text.replace(text.find("name: top,"), 10, "name: side,");
  const std::string file = dir + "/bad_camera_task.yaml";
  std::ofstream(file) << text;
  const CommandRun run =
      runNode("sim_node __name:=bad_sim_scene_camera _env:=scene _scene:=" + file);
  expectRefused(run, file + ": camera.name: the model");
  EXPECT_NE(run.output.find("has no camera 'side'"), std::string::npos) << run.output;
}

TEST(BadParams, SimNodeUnknownMode) {
  const CommandRun run = runNode("sim_node __name:=bad_sim_mode _mode:=foo");
  expectRefused(run, "~mode must be 'lockstep' or 'free_running', got 'foo'");
}

TEST(BadParams, SimNodeUnknownInitialTask) {
  const CommandRun run = runNode("sim_node __name:=bad_sim_task _initial_task:=99");
  expectRefused(run, "unknown task 99");
}

TEST(BadParams, SimNodeHoldLongerThanTheStepLimit) {
  const CommandRun run = runNode("sim_node __name:=bad_sim_hold _success_hold_steps:=51");
  expectRefused(run, "success_hold_steps must be in [1, max_steps = 50], got 51");
}

TEST(BadParams, SimNodeHoldOfZeroSteps) {
  const CommandRun run = runNode("sim_node __name:=bad_sim_hold0 _success_hold_steps:=0");
  expectRefused(run, "success_hold_steps must be in [1, max_steps = 50], got 0");
}

TEST(BadParams, ExpertDartNoiseOutOfRange) {
  const CommandRun run = runNode("expert_node __name:=bad_expert_dart _dart_noise:=1.5");
  expectRefused(run, "~dart_noise must be in [0, 1], got 1.5");
}

TEST(BadParams, RecorderWithoutOutDir) {
  const CommandRun run = runNode("recorder_node __name:=bad_recorder");
  expectRefused(run, "~out_dir is required");
}

TEST(BadParams, RecorderUnknownCompression) {
  const CommandRun run =
      runNode("recorder_node __name:=bad_recorder_compression _out_dir:=/tmp _compression:=foo");
  expectRefused(run, "~compression must be lz4, bz2 or none, got 'foo'");
}

TEST(BadParams, CollectorZeroEpisodesPerTask) {
  const CommandRun run = runNode("collector_node __name:=bad_collector _episodes_per_task:=0");
  expectRefused(run, "~episodes_per_task must be >= 1, got 0");
}

TEST(BadParams, TeleopUnknownKeySource) {
  const CommandRun run = runNode("teleop_node __name:=bad_teleop_keys _key_source:=joystick");
  expectRefused(run, "~key_source must be tty, stdin or topic, got 'joystick'");
}

TEST(BadParams, TeleopNegativeTask) {
  const CommandRun run =
      runNode("teleop_node __name:=bad_teleop_task _key_source:=topic _task:=-2");
  expectRefused(run, "~task must be a task id (>= 0), got -2");
}

TEST(BadParams, TeleopTaskNotAnInteger) {
  const CommandRun run = runNode("teleop_node __name:=bad_teleop_task_type _task:=red");
  expectRefused(run, "~task must be an integer");
}

TEST(BadParams, TeleopUnknownEnv) {
  const CommandRun run = runNode("teleop_node __name:=bad_teleop_env _env:=gridworld");
  expectRefused(run, "~env must be pointmass, pinpad or scene, got 'gridworld'");
}

TEST(BadParams, TeleopSceneWithoutItsFile) {
  const CommandRun run = runNode("teleop_node __name:=bad_teleop_scene _env:=scene");
  expectRefused(run, "~env scene needs ~scene");
}

TEST(BadParams, TeleopForceOutOfRange) {
  const CommandRun run =
      runNode("teleop_node __name:=bad_teleop_force _key_source:=topic _force:=1.5");
  expectRefused(run, "~force must be in (0, 1]");
}

TEST(BadParams, TeleopTtyWithoutATerminal) {
  // rostest starts this test in a session of its own, so there is no /dev/tty, and stdin is
  // /dev/null: the tty key source has nothing to read.
  const CommandRun run = runNode("teleop_node __name:=bad_teleop_tty _key_source:=tty </dev/null");
  expectRefused(run, "no terminal to read keys from");
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  return ssosil_testing::runNodeTests(argc, argv, "test_bad_params");
}
