// System test of parallel collection (parallel_collect.test): the same episodes collected by
// one worker and by several give byte-identical bags and one index with the same lines.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_testing/node_test.h>

namespace {

namespace fs = std::filesystem;

using ssosil_testing::CommandRun;

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> sortedNames(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

class ParallelCollect : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() / ("ssosil_parallel_collect_" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(work_); }

  // Collects into work_/<name> under this test's master; the launch must end by itself.
  fs::path collect(const std::string& name, const std::string& args) {
    const fs::path out = work_ / name;
    const CommandRun run =
        ssosil_testing::runCommand("timeout -k 5 150 roslaunch ssosil collect.launch " + args +
                                   " out:=" + out.string() + " 2>&1");
    EXPECT_TRUE(run.exited() && run.exitCode() == 0) << run.output;
    return out;
  }

  void expectSameDataset(const fs::path& serial, const fs::path& parallel, std::size_t bags) {
    const std::vector<std::string> names = sortedNames(serial);
    ASSERT_EQ(names.size(), bags + 1) << "bags and index.csv";
    EXPECT_EQ(sortedNames(parallel), names);
    for (const std::string& name : names) {
      if (name == "index.csv") continue;
      EXPECT_TRUE(fileBytes(serial / name) == fileBytes(parallel / name)) << name << " differs";
    }
    // One index: the header once, then the same lines (in the order the workers finished).
    std::vector<std::string> a = lines(serial / "index.csv"), b = lines(parallel / "index.csv");
    ASSERT_EQ(a.size(), bags + 1);
    ASSERT_EQ(b.size(), bags + 1);
    EXPECT_EQ(a.front(), b.front());
    EXPECT_EQ(a.front().rfind("file,", 0), 0u) << a.front();
    std::sort(a.begin() + 1, a.end());
    std::sort(b.begin() + 1, b.end());
    EXPECT_EQ(a, b);
  }

  fs::path work_;
};

TEST_F(ParallelCollect, ThreePinpadWorkersWriteTheSerialBags) {
  const std::string args = "env:=pinpad tasks:=0,1,2 episodes_per_task:=3 seed:=5";
  const fs::path serial = collect("serial", args);
  const fs::path parallel = collect("parallel", args + " workers:=3");
  expectSameDataset(serial, parallel, 9);
}

TEST_F(ParallelCollect, TwoPointmassWorkersWithDartNoiseWriteTheSerialBags) {
  // MuJoCo and the DART noise are seeded by the episode, not by the worker's history.
  const std::string args = "env:=pointmass tasks:=1,3 episodes_per_task:=2 dart_noise:=0.2";
  const fs::path serial = collect("serial", args);
  const fs::path parallel = collect("parallel", args + " workers:=2");
  expectSameDataset(serial, parallel, 4);
}

}  // namespace

int main(int argc, char** argv) {
  return ssosil_testing::runNodeTests(argc, argv, "test_parallel_collect");
}
