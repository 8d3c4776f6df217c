// The labels file of a learner run: given, made once by worker 0 from the bags' true tasks
// (and kept on resume), or waited for by the other workers.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/pipeline/run_labels.h"
#include "ssosil_learning/util/errors.h"

using namespace ssosil_learning;

namespace {

// Three tasks, five demos each (a scene env's, so the bags say how many tasks it has).
DemoDataset writeDataset(const test::TempDir& dir) {
  std::uint32_t seed = 0;
  for (int task = 0; task < 3; ++task)
    for (int d = 0; d < 5; ++d) {
      test::FixtureEpisode e;
      e.env = "my_scene";
      e.task_id = task;
      e.task_name = "reach_" + std::to_string(task);
      e.seed = seed;
      test::writeDemoBag(dir.file("demos/e" + std::to_string(seed++) + ".bag"), e);
    }
  return DemoDataset::load(dir.file("demos"));
}

const auto never = [] { return false; };

}  // namespace

TEST(RunLabels, AGivenFileIsUsedAsItIs) {
  test::TempDir dir;
  RunLabels r;
  r.given = "/somewhere/labels.yaml";
  r.run_dir = dir.file("run");
  EXPECT_EQ(runLabelsFile(r, DemoDataset(), never, [](const std::string&) {}), r.given);
  EXPECT_FALSE(std::filesystem::exists(r.run_dir));
}

TEST(RunLabels, WorkerZeroSplitsByTheTrueTasksOnceAndAResumeKeepsIt) {
  test::TempDir dir;
  const DemoDataset dataset = writeDataset(dir);
  RunLabels r;
  r.run_dir = dir.file("run");
  r.split.labelled_fraction = 0.5;
  r.split.held_out_tasks = {2};
  std::vector<std::string> logged;
  const std::string path =
      runLabelsFile(r, dataset, never, [&](const std::string& l) { logged.push_back(l); });
  EXPECT_EQ(path, dir.file("run/labels.yaml"));
  const LabelSet labels = LabelSet::load(path);
  EXPECT_EQ(labels.held_out.size(), 5u);  // every demo of task 2
  for (const LabelledDemo& d : labels.held_out) EXPECT_EQ(d.task_id, 2);
  for (const LabelledDemo& d : labels.labelled) EXPECT_NE(d.task_id, 2);
  EXPECT_FALSE(labels.unlabelled.empty());
  EXPECT_EQ(labels.task_names, (std::vector<std::string>{"reach_0", "reach_1", "reach_2"}));
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_NE(logged[0].find("5 held-out demos"), std::string::npos) << logged[0];

  // A resumed run trains on the same split, even with other split settings.
  r.split.labelled_fraction = 1.0;
  r.split.held_out_tasks = {};
  logged.clear();
  EXPECT_EQ(runLabelsFile(r, dataset, never, [&](const std::string& l) { logged.push_back(l); }),
            path);
  EXPECT_TRUE(logged.empty());
  EXPECT_EQ(LabelSet::load(path).held_out.size(), 5u);
}

TEST(RunLabels, OtherWorkersWaitForWorkerZerosFile) {
  test::TempDir dir;
  RunLabels r;
  r.run_dir = dir.file("run");
  r.rank = 1;
  r.timeout_s = 0.3;
  try {
    runLabelsFile(r, DemoDataset(), never, [](const std::string&) {});
    FAIL() << "worker 1 went on without worker 0's labels";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("worker 1: no " + dir.file("run/labels.yaml")),
              std::string::npos)
        << e.what();
  }
  std::filesystem::create_directories(r.run_dir);
  LabelSet().save(dir.file("run/labels.yaml"));
  r.timeout_s = 5.0;
  EXPECT_EQ(runLabelsFile(r, DemoDataset(), never, [](const std::string&) {}),
            dir.file("run/labels.yaml"));
}
