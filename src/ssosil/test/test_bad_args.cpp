// System test of refused launches (bad_args.test): train.launch and collect.launch started
// with a bad argument end by themselves, say why, and leave no directory behind (the
// default run dir is derived from dataset:=, the recorder's from out:=).
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <ros/ros.h>

namespace {

namespace fs = std::filesystem;

struct LaunchRun {
  int status = -1;     // pclose status
  std::string output;  // stdout and stderr
};

// Runs `roslaunch ssosil <args>` under this test's master, stopped after 90 s at worst.
LaunchRun runLaunch(const std::string& args) {
  LaunchRun run;
  const std::string command = "timeout -k 5 90 roslaunch ssosil " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "popen failed for: " << command;
    return run;
  }
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) run.output.append(buf.data(), n);
  run.status = ::pclose(pipe);
  return run;
}

void expectEndedSaying(const LaunchRun& run, const std::string& expected) {
  EXPECT_TRUE(WIFEXITED(run.status) && WEXITSTATUS(run.status) != 124)
      << "the launch did not end by itself:\n"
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
  const LaunchRun run = runLaunch("train.launch env:=pinpad dataset:=" + dataset.string());
  expectEndedSaying(run, dataset.string());
  EXPECT_FALSE(fs::exists(work_ / "missing")) << "the default run dir was created";
}

TEST_F(BadArgs, TrainLaunchWithoutBagsCreatesNothing) {
  fs::create_directories(work_ / "empty");
  const LaunchRun run =
      runLaunch("train.launch env:=pinpad dataset:=" + (work_ / "empty").string());
  expectEndedSaying(run, "no .bag files");
  EXPECT_FALSE(fs::exists(work_ / "runs")) << "the default run dir was created";
}

TEST_F(BadArgs, CollectLaunchRefusedByTheCollectorCreatesNothing) {
  const fs::path out = work_ / "zero" / "demos";
  const LaunchRun run =
      runLaunch("collect.launch env:=pinpad episodes_per_task:=0 out:=" + out.string());
  expectEndedSaying(run, "~episodes_per_task must be >= 1, got 0");
  EXPECT_FALSE(fs::exists(work_ / "zero")) << "the output directory was created";
}

TEST_F(BadArgs, CollectLaunchWithAnUnknownTaskCreatesNothing) {
  const fs::path out = work_ / "unknown" / "demos";
  const LaunchRun run = runLaunch("collect.launch env:=pinpad tasks:=99 out:=" + out.string());
  expectEndedSaying(run, "unknown task id 99");
  EXPECT_FALSE(fs::exists(work_ / "unknown")) << "the output directory was created";
}

TEST_F(BadArgs, CollectLaunchIntoAFileIsRefused) {
  const fs::path file = work_ / "a_file";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fclose(f);
  }
  const LaunchRun run = runLaunch("collect.launch env:=pinpad out:=" + (file / "demos").string());
  expectEndedSaying(run, file.string() + " is not a directory");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_bad_args");
  ros::NodeHandle nh;
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
