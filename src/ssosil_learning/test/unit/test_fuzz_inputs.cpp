// The fuzz targets' inputs, replayed in every build: each hand-made seed and each input the
// fuzzer found (test/fuzz/inputs/<target>/; scripts/fuzz.sh adds its finds there), plus the
// sample demo bags and the shipped configs and robot files, keep every promise of the
// targets.

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ssosil_testing/fuzz.h>

#include "../fuzz/fuzz_targets.h"

namespace {

using ssosil_testing::fuzzInputs;

std::vector<std::string> inputs(const std::string& target,
                                const std::vector<std::string>& more = {}) {
  std::vector<std::string> files = fuzzInputs("test/fuzz/inputs/" + target);
  for (const std::string& dir : more)
    for (const std::string& file : fuzzInputs(dir)) files.push_back(file);
  return files;
}

void expectKept(const std::vector<std::string>& files, ssosil_testing::FuzzTarget target) {
  ASSERT_FALSE(files.empty());
  for (const std::string& failure : ssosil_testing::replayFuzzInputs(files, target))
    ADD_FAILURE() << failure;
}

TEST(FuzzInputs, BagReader) {
  expectKept(inputs("bag_reader", {"../../bags/pointmass", "../../bags/pinpad"}),
             ssosil_learning::fuzz::bagReader);
}

TEST(FuzzInputs, LabelsFile) {
  expectKept(inputs("labels_file"), ssosil_learning::fuzz::labelsFile);
}

TEST(FuzzInputs, ExperimentConfig) {
  expectKept(inputs("experiment_config", {"config"}), ssosil_learning::fuzz::experimentConfig);
}

TEST(FuzzInputs, RobotConfig) {
  expectKept(inputs("robot_config", {"config"}), ssosil_learning::fuzz::robotConfig);
}

}  // namespace
