// The pipeline directory's names: phases parse back to their rounds, and the report lists the
// trained runs in order, as far as each has a checkpoint.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bag_fixtures.h"
#include "ssosil_learning/eval/retrieval_report.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

namespace fs = std::filesystem;

// The files that make a directory a complete checkpoint (their contents are not read).
void fakeCheckpoint(const fs::path& run_dir) {
  const fs::path ckpt = run_dir / checkpointName(10);
  fs::create_directories(ckpt);
  std::ofstream(ckpt / CHECKPOINT_META_FILE) << "step: 10\n";
  std::ofstream(ckpt / CHECKPOINT_MODEL_FILE) << "weights";
}

TEST(RunLayout, PhasesParseBackToTheirRounds) {
  EXPECT_EQ(trainerRound(TEACHER_PHASE), 0);
  EXPECT_EQ(trainerRound(studentPhase(3)), 3);
  EXPECT_EQ(relabelRound(relabelPhase(2)), 2);
  for (const char* other :
       {"student_", "student_0", "student_x", "student_-1", "relabel_round_1", "teachers", ""})
    EXPECT_EQ(trainerRound(other), -1) << other;
  for (const char* other : {"relabel_round_", "relabel_round_0", "student_1", "relabel_round_1a"})
    EXPECT_EQ(relabelRound(other), -1) << other;
}

TEST(RunLayout, EachRoundIsRelabelledByTheRunBeforeIt) {
  EXPECT_EQ(relabellingRunDir("/p", 1), "/p/teacher");
  EXPECT_EQ(relabellingRunDir("/p", 3), "/p/student_2");
  EXPECT_EQ(relabelDir("/p", 2), "/p/relabel_round_2");
  EXPECT_EQ(reportDir("/p"), "/p/report");
}

TEST(RunLayout, TrainedRunsStopAtTheFirstWithoutACheckpoint) {
  test::TempDir dir;
  EXPECT_TRUE(trainedRunDirs(dir.path()).empty());
  EXPECT_THROW(pipelineReportEntries(dir.path()), ConfigError);
  fakeCheckpoint(phaseDir(dir.path(), TEACHER_PHASE));
  fakeCheckpoint(phaseDir(dir.path(), studentPhase(1)));
  fs::create_directories(phaseDir(dir.path(), studentPhase(2)));  // started, no checkpoint yet
  fakeCheckpoint(phaseDir(dir.path(), studentPhase(3)));
  const std::vector<std::string> want = {dir.file("teacher"), dir.file("student_1")};
  EXPECT_EQ(trainedRunDirs(dir.path()), want);
  const auto entries = pipelineReportEntries(dir.path());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].checkpoint, dir.file("student_1"));
  EXPECT_TRUE(entries[1].method.empty());
}

}  // namespace
}  // namespace ssosil_learning
