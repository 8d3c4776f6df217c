// Node tests (run by bad_params.test): each node binary, started as a child process under the
// test's master with one bad private parameter, must exit non-zero on its own and say why.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include <ros/ros.h>

namespace ssosil_sim {
namespace {

constexpr int TIMEOUT_EXIT = 124;  // what `timeout` returns when it had to stop the child

struct NodeRun {
  bool exited = false;  // ended by itself (not by a signal)
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs `rosrun ssosil_sim <args>`, bounded by `timeout` (TERM after 20 s, KILL 5 s later).
NodeRun runNode(const std::string& args) {
  const std::string command = "timeout -k 5 20 rosrun ssosil_sim " + args + " 2>&1";
  NodeRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "popen failed for: " << command;
    return run;
  }
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) run.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  run.exited = status != -1 && WIFEXITED(status);
  run.exit_code = run.exited ? WEXITSTATUS(status) : -1;
  return run;
}

// Expects the node to have failed on its own with a message containing `expected`.
void expectRefused(const NodeRun& run, const std::string& expected) {
  ASSERT_TRUE(run.exited) << run.output;
  EXPECT_NE(run.exit_code, TIMEOUT_EXIT) << "the node did not exit by itself:\n" << run.output;
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(expected), std::string::npos) << "expected '" << expected << "' in:\n"
                                                          << run.output;
}

TEST(BadParams, SimNodeUnknownEnv) {
  const NodeRun run = runNode("sim_node __name:=bad_sim_env _env:=foo");
  expectRefused(run, "unknown env 'foo'");
}

TEST(BadParams, SimNodeUnknownMode) {
  const NodeRun run = runNode("sim_node __name:=bad_sim_mode _mode:=foo");
  expectRefused(run, "~mode must be 'lockstep' or 'free_running', got 'foo'");
}

TEST(BadParams, SimNodeUnknownInitialTask) {
  const NodeRun run = runNode("sim_node __name:=bad_sim_task _initial_task:=99");
  expectRefused(run, "unknown task 99");
}

TEST(BadParams, SimNodeHoldLongerThanTheStepLimit) {
  const NodeRun run = runNode("sim_node __name:=bad_sim_hold _success_hold_steps:=51");
  expectRefused(run, "success_hold_steps must be in [1, max_steps = 50], got 51");
}

TEST(BadParams, SimNodeHoldOfZeroSteps) {
  const NodeRun run = runNode("sim_node __name:=bad_sim_hold0 _success_hold_steps:=0");
  expectRefused(run, "success_hold_steps must be in [1, max_steps = 50], got 0");
}

TEST(BadParams, ExpertDartNoiseOutOfRange) {
  const NodeRun run = runNode("expert_node __name:=bad_expert_dart _dart_noise:=1.5");
  expectRefused(run, "~dart_noise must be in [0, 1], got 1.5");
}

TEST(BadParams, RecorderWithoutOutDir) {
  const NodeRun run = runNode("recorder_node __name:=bad_recorder");
  expectRefused(run, "~out_dir is required");
}

TEST(BadParams, RecorderUnknownCompression) {
  const NodeRun run =
      runNode("recorder_node __name:=bad_recorder_compression _out_dir:=/tmp _compression:=foo");
  expectRefused(run, "~compression must be lz4, bz2 or none, got 'foo'");
}

TEST(BadParams, CollectorZeroEpisodesPerTask) {
  const NodeRun run = runNode("collector_node __name:=bad_collector _episodes_per_task:=0");
  expectRefused(run, "~episodes_per_task must be >= 1, got 0");
}

TEST(BadParams, TeleopUnknownKeySource) {
  const NodeRun run = runNode("teleop_node __name:=bad_teleop_keys _key_source:=joystick");
  expectRefused(run, "~key_source must be tty, stdin or topic, got 'joystick'");
}

TEST(BadParams, TeleopNegativeTask) {
  const NodeRun run = runNode("teleop_node __name:=bad_teleop_task _key_source:=topic _task:=-2");
  expectRefused(run, "~task must be a task id (>= 0), got -2");
}

TEST(BadParams, TeleopTaskNotAnInteger) {
  const NodeRun run = runNode("teleop_node __name:=bad_teleop_task_type _task:=red");
  expectRefused(run, "~task must be an integer");
}

TEST(BadParams, TeleopUnknownEnv) {
  const NodeRun run = runNode("teleop_node __name:=bad_teleop_env _env:=gridworld");
  expectRefused(run, "~env must be pointmass or pinpad, got 'gridworld'");
}

TEST(BadParams, TeleopForceOutOfRange) {
  const NodeRun run =
      runNode("teleop_node __name:=bad_teleop_force _key_source:=topic _force:=1.5");
  expectRefused(run, "~force must be in (0, 1]");
}

TEST(BadParams, TeleopTtyWithoutATerminal) {
  // rostest starts this test in a session of its own, so there is no /dev/tty, and stdin is
  // /dev/null: the tty key source has nothing to read.
  const NodeRun run = runNode("teleop_node __name:=bad_teleop_tty _key_source:=tty </dev/null");
  expectRefused(run, "no terminal to read keys from");
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bad_params");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return result;
}
