// System test of refused launches (bad_args.test): train.launch and collect.launch started
// with a bad argument end by themselves, say why, and leave no directory behind (the
// default run dir is derived from dataset:=, the recorder's from out:=).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_testing/node_test.h>

namespace {

namespace fs = std::filesystem;

using ssosil_testing::CommandRun;

// Runs `roslaunch ssosil <args>` under this test's master, stopped after 90 s at worst.
CommandRun runLaunch(const std::string& args) {
  return ssosil_testing::runCommand("timeout -k 5 90 roslaunch ssosil " + args + " 2>&1");
}

void expectEndedSaying(const CommandRun& run, const std::string& expected) {
  EXPECT_TRUE(run.exited() && run.exitCode() != 124) << "the launch did not end by itself:\n"
                                                     << run.output;
  EXPECT_NE(run.output.find(expected), std::string::npos) << "expected '" << expected << "' in:\n"
                                                          << run.output;
}

class BadArgs : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() / ("ssosil_bad_args_" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(work_); }
  fs::path work_;
};

TEST_F(BadArgs, TrainLaunchWithAMissingDatasetCreatesNothing) {
  const fs::path dataset = work_ / "missing" / "demos";
  const CommandRun run = runLaunch("train.launch env:=pinpad dataset:=" + dataset.string());
  expectEndedSaying(run, dataset.string());
  EXPECT_FALSE(fs::exists(work_ / "missing")) << "the default run dir was created";
}

TEST_F(BadArgs, TrainLaunchWithoutBagsCreatesNothing) {
  fs::create_directories(work_ / "empty");
  const CommandRun run =
      runLaunch("train.launch env:=pinpad dataset:=" + (work_ / "empty").string());
  expectEndedSaying(run, "no .bag files");
  EXPECT_FALSE(fs::exists(work_ / "runs")) << "the default run dir was created";
}

// Pseudo-labels start in round 2: asked for with one round, the learner says so and trains
// nothing.
TEST_F(BadArgs, TrainLaunchWithLabelClustersAndOneRoundIsRefused) {
  const CommandRun run = runLaunch(
      "train.launch env:=pinpad dataset:=$(rospack find ssosil)/bags/pinpad rounds:=1 "
      "label_clusters:=4 run_dir:=" +
      (work_ / "run").string());
  expectEndedSaying(run, "rounds must be >= 2");
  EXPECT_FALSE(fs::exists(work_ / "run" / "teacher")) << "a teacher was trained";
}

// Every pipeline setting reaches the learner by its name (ivf_lists here), and a value of
// the wrong type is refused, not replaced by the default.
TEST_F(BadArgs, TrainLaunchSettingsReachTheLearnerAndAreChecked) {
  const std::string base =
      "train.launch env:=pinpad dataset:=$(rospack find ssosil)/bags/pinpad run_dir:=" +
      (work_ / "run").string();
  expectEndedSaying(runLaunch(base + " index:=ivf ivf_lists:=-1"), "~ivf_lists must be >= 0");
  expectEndedSaying(runLaunch(base + " k:=many"), "~k has a value of the wrong type");
  EXPECT_FALSE(fs::exists(work_ / "run" / "teacher")) << "a teacher was trained";
}

TEST_F(BadArgs, CollectLaunchRefusedByTheCollectorCreatesNothing) {
  const fs::path out = work_ / "zero" / "demos";
  const CommandRun run =
      runLaunch("collect.launch env:=pinpad episodes_per_task:=0 out:=" + out.string());
  expectEndedSaying(run, "~episodes_per_task must be >= 1, got 0");
  EXPECT_FALSE(fs::exists(work_ / "zero")) << "the output directory was created";
}

TEST_F(BadArgs, CollectLaunchWithAnUnknownTaskCreatesNothing) {
  const fs::path out = work_ / "unknown" / "demos";
  const CommandRun run = runLaunch("collect.launch env:=pinpad tasks:=99 out:=" + out.string());
  expectEndedSaying(run, "unknown task id 99");
  EXPECT_FALSE(fs::exists(work_ / "unknown")) << "the output directory was created";
}

TEST_F(BadArgs, CollectLaunchWithZeroWorkersCreatesNothing) {
  const fs::path out = work_ / "noworkers" / "demos";
  const CommandRun run = runLaunch("collect.launch env:=pinpad workers:=0 out:=" + out.string());
  expectEndedSaying(run, "~workers must be >= 1, got 0");
  EXPECT_FALSE(fs::exists(work_ / "noworkers")) << "the output directory was created";
}

TEST_F(BadArgs, CollectLaunchWithADemonstratorTheEnvLacksRecordsNothing) {
  const fs::path out = work_ / "demonstrator" / "demos";
  const CommandRun run =
      runLaunch("collect.launch env:=pinpad demonstrator:=teleop out:=" + out.string());
  expectEndedSaying(run, "no demonstrator 'teleop' for env 'pinpad' (its demonstrators: expert");
  // The recorder may have made the directory before the expert node stopped: no bag in it.
  if (fs::exists(out))
    for (const auto& e : fs::directory_iterator(out))
      EXPECT_NE(e.path().extension(), ".bag") << e.path();
}

TEST_F(BadArgs, CollectLaunchIntoAFileIsRefused) {
  const fs::path file = work_ / "a_file";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fclose(f);
  }
  const CommandRun run = runLaunch("collect.launch env:=pinpad out:=" + (file / "demos").string());
  expectEndedSaying(run, file.string() + " is not a directory");
}

}  // namespace

int main(int argc, char** argv) {
  return ssosil_testing::runNodeTests(argc, argv, "test_bad_args");
}
