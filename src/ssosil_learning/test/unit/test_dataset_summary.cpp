// dataset_summary as a user runs it: the verified count, --verify, rollouts recorded with
// stock rosbag, and a refused mixed directory (exit status and what it prints).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <string>

#include "bag_fixtures.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {
namespace {

using test::FixtureEpisode;
using test::TempDir;
using test::writeDemoBag;

struct ToolRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

ToolRun runSummary(const std::string& args) {
  const auto [status, output] = runCommand(std::string(DATASET_SUMMARY) + " " + args + " 2>&1");
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

FixtureEpisode episode(std::uint32_t seed, int task, int info_version = 3) {
  FixtureEpisode e;
  e.seed = seed;
  e.task_id = task;
  e.info_version = info_version;
  return e;
}

TEST(DatasetSummary, CountsVerifiedBagsAndVerifyRequiresEvery) {
  TempDir dir;
  writeDemoBag(dir.file("a.bag"), episode(1, 0));
  writeDemoBag(dir.file("b.bag"), episode(2, 1, 2));  // recorded before digests
  const ToolRun plain = runSummary(dir.path());
  EXPECT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(plain.output.find("verified     1 of 2 bags"), std::string::npos) << plain.output;
  EXPECT_NE(plain.output.find("no digest: b.bag"), std::string::npos) << plain.output;

  const ToolRun strict = runSummary(dir.path() + " --verify");
  EXPECT_EQ(strict.exit_code, 1) << strict.output;
  EXPECT_NE(strict.output.find("--verify: 1 bag(s) carry no content digest"), std::string::npos)
      << strict.output;

  std::filesystem::remove(dir.file("b.bag"));
  const ToolRun all = runSummary(dir.path() + " --verify");
  EXPECT_EQ(all.exit_code, 0) << all.output;
  EXPECT_NE(all.output.find("verified     1 of 1 bags"), std::string::npos) << all.output;
}

TEST(DatasetSummary, ListsRolloutsRecordedWithStockRosbagAndTheirSource) {
  TempDir dir;
  writeDemoBag(dir.file("a.bag"), episode(1, 0));
  FixtureEpisode rollout = episode(2, 3);
  rollout.write_info = false;  // `rosbag record /sim/image /sim/action /sim/status`
  rollout.image_topic = "/sim/image";
  rollout.action_topic = "/sim/action";
  rollout.status_topic = "/sim/status";
  writeDemoBag(dir.file("rollout.bag"), rollout);
  rollout.write_status = false;
  writeDemoBag(dir.file("rollout_no_status.bag"), rollout);
  const ToolRun run = runSummary(dir.path());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("episodes     3"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("rosbag record: rollout.bag (/sim/image, /sim/action, /sim/status), "
                            "task 3"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("rosbag record: rollout_no_status.bag (/sim/image, /sim/action), "
                            "task unknown"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("verified     1 of 3 bags"), std::string::npos) << run.output;
}

TEST(DatasetSummary, RefusesAMixedDirectoryAlsoWhenSkipping) {
  TempDir dir;
  FixtureEpisode pinpad = episode(1, 0);
  pinpad.env = "pinpad";
  writeDemoBag(dir.file("a.bag"), pinpad);
  writeDemoBag(dir.file("b.bag"), episode(2, 0));
  writeDemoBag(dir.file("c.bag"), episode(3, 1));
  const ToolRun run = runSummary(dir.path() + " --skip-invalid");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("mixes datasets: 2 of 3 bags differ from a.bag"), std::string::npos)
      << run.output;
}

TEST(DatasetSummary, ListsEverySkippedBagWithItsReason) {
  TempDir dir;
  writeDemoBag(dir.file("a.bag"), episode(1, 0));
  test::writeRandomBytes(dir.file("b.bag"), 300);
  FixtureEpisode corrupt = episode(3, 1);
  corrupt.corrupt_image_at = 1;
  writeDemoBag(dir.file("c.bag"), corrupt);
  const ToolRun run = runSummary(dir.path() + " --skip-invalid");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("skipped      2"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("b.bag: cannot read bag"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("c.bag: content digest mismatch"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace ssosil_learning
