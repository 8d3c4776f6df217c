// The 95 % interval every success rate is reported with, against values computed by hand
// from Wilson's formula (z = 1.96): (p + z²/2n ± z sqrt(p(1-p)/n + z²/4n²)) / (1 + z²/n).
#include <gtest/gtest.h>

#include <stdexcept>

#include "ssosil_learning/eval/evaluation.h"
#include "ssosil_learning/eval/success_interval.h"

using namespace ssosil_learning;

TEST(SuccessInterval, NoneOfN) {
  // 0 of 10: [0, z²/n / (1 + z²/n)] = [0, 0.38415 / 1.38415].
  const RateInterval ci = wilsonInterval(0, 10);
  EXPECT_EQ(ci.low, 0.0);
  EXPECT_NEAR(ci.high, 0.27753, 5e-5);
}

TEST(SuccessInterval, AllOfN) {
  const RateInterval ci = wilsonInterval(10, 10);
  EXPECT_NEAR(ci.low, 0.72247, 5e-5);
  EXPECT_EQ(ci.high, 1.0);
  // 100 of 100 is still short of certainty.
  EXPECT_NEAR(wilsonInterval(100, 100).low, 0.96300, 5e-5);
}

TEST(SuccessInterval, HalfOfAHundred) {
  // centre 0.5, half-width 1.96 sqrt(0.0025 + 0.000096) / 1.038415 = 0.09617.
  const RateInterval ci = wilsonInterval(50, 100);
  EXPECT_NEAR(ci.low, 0.40383, 5e-5);
  EXPECT_NEAR(ci.high, 0.59617, 5e-5);
}

TEST(SuccessInterval, AsymmetricNearTheEnds) {
  // 99 of 100: [0.94551, 0.99823]; the interval leans towards the middle.
  const RateInterval ci = wilsonInterval(99, 100);
  EXPECT_NEAR(ci.low, 0.94551, 5e-5);
  EXPECT_NEAR(ci.high, 0.99823, 5e-5);
  EXPECT_GT(0.99 - ci.low, ci.high - 0.99);
}

TEST(SuccessInterval, NarrowsWithTrials) {
  const RateInterval a = wilsonInterval(30, 100), b = wilsonInterval(300, 1000);
  EXPECT_LT(b.high - b.low, a.high - a.low);
  EXPECT_LT(a.low, 0.3);
  EXPECT_GT(a.high, 0.3);
}

TEST(SuccessInterval, NoTrialsSaysNothingAndBadCountsThrow) {
  const RateInterval ci = wilsonInterval(0, 0);
  EXPECT_EQ(ci.low, 0.0);
  EXPECT_EQ(ci.high, 1.0);
  EXPECT_THROW(wilsonInterval(5, 4), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(-1, 4), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(0, -1), std::invalid_argument);
}

TEST(SuccessInterval, GroupRatesPoolAndPrintTheirInterval) {
  GroupRate a, b;
  a.trials = 100;
  a.successes = 40;
  b.trials = 100;
  b.successes = 60;
  a += b;
  EXPECT_EQ(a.trials, 200);
  EXPECT_EQ(a.successes, 100);
  EXPECT_EQ(successText(a), "50.0 % (100/200, 95 % CI 43.1-56.9 %)");
  EXPECT_EQ(successText(GroupRate{}), "n/a");
}
