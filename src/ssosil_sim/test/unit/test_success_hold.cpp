// The pointmass success rule on hand-made trajectories (within the radius or not, per step).
#include <gtest/gtest.h>

#include <vector>

#include "ssosil_sim/errors.h"
#include "ssosil_sim/success_hold.h"

using ssosil_sim::ConfigError;
using ssosil_sim::SuccessHold;

namespace {

// Feeds the steps in order; returns the 1-based step at which the rule was met, 0 if never.
int metAt(int hold_steps, const std::vector<bool>& within) {
  SuccessHold rule(hold_steps);
  for (std::size_t i = 0; i < within.size(); ++i) {
    if (rule.update(within[i])) return static_cast<int>(i) + 1;
  }
  return 0;
}

std::vector<bool> steps(std::initializer_list<std::pair<bool, int>> runs) {
  std::vector<bool> out;
  for (const auto& run : runs) out.insert(out.end(), run.second, run.first);
  return out;
}

}  // namespace

TEST(SuccessHold, NeverWithinFails) { EXPECT_EQ(metAt(10, steps({{false, 50}})), 0); }

TEST(SuccessHold, WithinForTheHoldSucceedsAtItsLastStep) {
  EXPECT_EQ(metAt(10, steps({{false, 7}, {true, 10}})), 17);
  EXPECT_EQ(metAt(10, steps({{true, 50}})), 10);
  EXPECT_EQ(metAt(1, steps({{false, 3}, {true, 1}, {false, 5}})), 4);
}

TEST(SuccessHold, NineStepsThenOutFails) {
  EXPECT_EQ(metAt(10, steps({{false, 5}, {true, 9}, {false, 1}, {true, 9}, {false, 26}})), 0);
}

TEST(SuccessHold, LeavingRestartsTheCount) {
  // In for 9, out for one step, then in for 10: met 10 steps after re-entering.
  EXPECT_EQ(metAt(10, steps({{true, 9}, {false, 1}, {true, 10}})), 20);
}

TEST(SuccessHold, StaysMetAfterLeavingAndResetClearsIt) {
  SuccessHold rule(2);
  rule.update(true);
  EXPECT_FALSE(rule.met());
  EXPECT_EQ(rule.consecutiveSteps(), 1);
  EXPECT_TRUE(rule.update(true));
  EXPECT_TRUE(rule.update(false));
  EXPECT_EQ(rule.consecutiveSteps(), 0);
  rule.reset();
  EXPECT_FALSE(rule.met());
  EXPECT_FALSE(rule.update(true));
}

TEST(SuccessHold, HoldBelowOneIsRefused) {
  EXPECT_THROW(SuccessHold(0), ConfigError);
  EXPECT_THROW(SuccessHold(-3), ConfigError);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
