// The learner node's logic without ROS (Learner) against a recording port: relabel calls are
// refused while the pipeline runs, the pipeline's phases reach the port in order and a
// relabel afterwards pairs the next round; a bad dataset fails with the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/pipeline/learner.h"
#include "synthetic_data.h"

using namespace ssosil_learning;
namespace fs = std::filesystem;

namespace {

class RecordingPort : public LearnerPort {
 public:
  std::vector<std::string> phases, infos, warnings, errors;
  int progress_messages = 0;
  void info(const std::string& t) override { infos.push_back(t); }
  void warn(const std::string& t) override { warnings.push_back(t); }
  void error(const std::string& t) override { errors.push_back(t); }
  void progress(const StepMetrics&, const std::string&) override { ++progress_messages; }
  void phase(const std::string& p, const std::string&) override {
    if (phases.empty() || phases.back() != p) phases.push_back(p);
  }
  bool keepGoing() override { return true; }
};

LearnerNodeOptions tinyLearner(const test::TempDir& dir) {
  const std::string data = dir.file("demos");
  fs::create_directories(data);
  for (int t = 0; t < 2; ++t)
    for (int d = 0; d < 4; ++d) {
      test::FixtureEpisode e;
      e.task_id = t;
      e.seed = static_cast<std::uint32_t>(10 * t + d);
      e.width = e.height = 16;
      e.steps = 6;
      test::writeDemoBag(data + "/t" + std::to_string(t) + "_d" + std::to_string(d) + ".bag", e);
    }
  ExperimentConfig c = testing_data::tinyConfig();
  c.env = "pointmass";
  c.optim.batch_size = 4;
  c.optim.ssl_batch_size = 4;
  c.model.image_size = 8;
  c.model.conv_strides = {2, 1, 1, 1, 1};
  saveExperimentConfig(c, dir.file("config.yaml"));
  LearnerNodeOptions o;
  o.config = dir.file("config.yaml");
  o.dataset = data;
  o.run_dir = dir.file("run");
  o.labelled_fraction = 0.5;
  o.held_out_tasks = {2, 3, 4, 5, 6, 7, 8, 9};  // no demos of them
  o.report = false;
  o.pipeline.rounds = 1;
  o.pipeline.k = 1;
  o.pipeline.teacher_steps = 4;
  o.pipeline.student_steps = 4;
  return o;
}

TEST(Learner, RunsThePipelineAndThenRelabelsTheNextRound) {
  test::TempDir dir;
  RecordingPort port;
  Learner learner(tinyLearner(dir), port);
  const LearnerRelabel early = learner.relabel(1, 0);
  EXPECT_FALSE(early.success);
  EXPECT_NE(early.message.find("the learner is busy (phase 'loading')"), std::string::npos)
      << early.message;

  learner.run();
  ASSERT_TRUE(port.errors.empty()) << port.errors.front();
  EXPECT_TRUE(learner.finished());
  EXPECT_FALSE(learner.failed());
  EXPECT_EQ(learner.phase(), "done");
  EXPECT_EQ(port.phases, (std::vector<std::string>{"loading", "teacher", "relabel_round_1",
                                                   "student_1", "done"}));
  EXPECT_GT(port.progress_messages, 0);
  // The split was made into the run dir: 2 of 4 demos per task labelled.
  EXPECT_TRUE(fs::exists(dir.file("run/labels.yaml")));

  const LearnerRelabel r = learner.relabel(1, 0);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.result.round, 2);  // the student of round 1 relabels round 2
  EXPECT_GT(r.result.num_unlabelled, 0u);
  EXPECT_EQ(r.result.num_pairs, r.result.num_unlabelled);
  EXPECT_TRUE(fs::exists(dir.file("run/relabel_round_2/pseudo_pairs.csv")));
  const LearnerRelabel bad = learner.relabel(1, -1);
  EXPECT_FALSE(bad.success);
  EXPECT_NE(bad.message.find("round must be >= 0"), std::string::npos) << bad.message;
}

TEST(Learner, ABadDatasetFailsWithTheReasonAndRefusesRelabels) {
  test::TempDir dir;
  LearnerNodeOptions o = tinyLearner(dir);
  o.dataset = dir.file("no_such_dir");
  RecordingPort port;
  Learner learner(o, port);
  learner.run();
  EXPECT_TRUE(learner.failed());
  EXPECT_EQ(learner.phase(), "failed");
  ASSERT_EQ(port.errors.size(), 1u);
  EXPECT_NE(port.errors[0].find("no_such_dir"), std::string::npos) << port.errors[0];
  EXPECT_EQ(port.phases.back(), "failed");
  EXPECT_FALSE(fs::exists(dir.file("run")));  // nothing left behind
  const LearnerRelabel r = learner.relabel(1, 0);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("no dataset is loaded"), std::string::npos) << r.message;
}

}  // namespace
