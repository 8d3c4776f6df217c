#include "ssosil_learning/util/cpu_share.h"

#include <gtest/gtest.h>

namespace ssosil_learning {

TEST(CpuShare, AJobThatFitsGetsNoWarning) {
  EXPECT_EQ(oversubscriptionWarning(2, 2, 0), "");
  EXPECT_EQ(oversubscriptionWarning(2, 4, 2), "");
  EXPECT_EQ(oversubscriptionWarning(1, 2, 5), "");   // one thread waits for no other
  EXPECT_EQ(oversubscriptionWarning(2, 2, -1), "");  // load unknown
}

TEST(CpuShare, AJobBesideOthersIsToldWhatIsFree) {
  const std::string w = oversubscriptionWarning(2, 2, 1);
  EXPECT_NE(w.find("2 threads asked for, but 1 other thread(s)"), std::string::npos) << w;
  EXPECT_NE(w.find("2 cores, leaving 1"), std::string::npos) << w;
  EXPECT_NE(w.find("set threads=1"), std::string::npos) << w;
  EXPECT_NE(oversubscriptionWarning(4, 2, 3).find("leaving 0"), std::string::npos);
  EXPECT_NE(oversubscriptionWarning(4, 2, 3).find("set threads=1"), std::string::npos);
}

TEST(CpuShare, TheRunningCountOfOthersIsReadOnLinux) {
  const int others = otherRunnableThreads();
  EXPECT_GE(others, 0);
}

}  // namespace ssosil_learning
