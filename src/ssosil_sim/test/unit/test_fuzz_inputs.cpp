// The fuzz targets' inputs, replayed in every build: each hand-made seed and each input the
// fuzzer found (test/fuzz/inputs/<target>/; scripts/fuzz.sh adds its finds there) keeps
// every promise of the targets.

#include <gtest/gtest.h>
#include <ssosil_testing/fuzz.h>

#include "../fuzz/fuzz_targets.h"

TEST(FuzzInputs, ActionMessage) {
  const auto files = ssosil_testing::fuzzInputs("test/fuzz/inputs/action_message");
  ASSERT_FALSE(files.empty());
  for (const std::string& failure :
       ssosil_testing::replayFuzzInputs(files, ssosil_sim::fuzz::actionMessages))
    ADD_FAILURE() << failure;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
