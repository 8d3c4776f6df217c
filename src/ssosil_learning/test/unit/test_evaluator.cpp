// The closed-loop evaluation core (runEvaluation) against a scripted sim: the trials of the
// plan run in order, each episode to its end, their outcomes and the sim's rule reach the
// report; a sim that stops answering, runs another env or changes its rule is reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/policy/evaluator.h"
#include "ssosil_learning/util/errors.h"

using namespace ssosil_learning;

namespace {

LabelSet smallLabels() {
  LabelSet l;
  l.env = "pointmass";
  l.held_out_tasks = {3};
  for (int t = 0; t < 3; ++t) {
    l.labelled.push_back({"train_t" + std::to_string(t) + ".bag", t});
    l.validation.push_back({"val_t" + std::to_string(t) + ".bag", t});
  }
  l.held_out.push_back({"held_t3.bag", 3});
  return l;
}

// Episodes of `steps` steps; even tasks succeed at their last step.
class ScriptedSim : public EvalPort {
 public:
  int steps = 3;
  std::string env = "pointmass";
  int silent_trial = -1;       // this reset's episode never passes step 1
  int rule_change_trial = -1;  // this reset's episode reports another hold rule
  std::vector<EvalTrial> resets;
  std::vector<PolicyAction> actions;

  ActionSpace connect() override { return {false, 2}; }
  bool reset(const EvalTrial& trial, std::string*) override {
    resets.push_back(trial);
    step_ = 0;
    return true;
  }
  bool observe(std::uint32_t step, Clock::time_point, TrialObservation* out) override {
    const int trial = static_cast<int>(resets.size()) - 1;
    if (trial == silent_trial && step >= 1) return false;
    EXPECT_EQ(step, step_);
    *out = TrialObservation();
    out->env = env;
    out->step = step_;
    out->done = static_cast<int>(step_) == steps;
    out->success = out->done && resets.back().task_id % 2 == 0;
    out->rule = {50, trial == rule_change_trial ? 5 : 10, 0.05};
    out->rgb = frame_.data();
    out->width = out->height = 4;
    PointmassPositions p;
    p.agent_x = 0.1 * step_;
    out->positions = p;
    return true;
  }
  void act(const PolicyAction& a) override {
    actions.push_back(a);
    ++step_;
  }
  bool interrupted() const override { return false; }
  void info(const std::string&) override {}
  void warn(const std::string& text) override { warnings.push_back(text); }
  std::vector<std::string> warnings;

 private:
  std::uint32_t step_ = 0;
  std::vector<std::uint8_t> frame_ = std::vector<std::uint8_t>(48, 7);
};

EvalConfig randomConfig(const test::TempDir& dir) {
  smallLabels().save(dir.file("labels.yaml"));
  EvalConfig c;
  c.policy = "random";
  c.labels_file = dir.file("labels.yaml");
  c.trials = 4;
  c.seeds = {0, 1};
  c.out_dir = dir.file("eval");
  return c;
}

}  // namespace

TEST(Evaluator, RunsThePlansTrialsEachToItsEnd) {
  test::TempDir dir;
  const EvalConfig c = randomConfig(dir);
  ScriptedSim sim;
  const EvalReport report = runEvaluation(c, sim);

  ASSERT_EQ(report.trials.size(), 16u);  // 2 seeds x 2 groups x 4 trials
  ASSERT_EQ(sim.resets.size(), 16u);
  EXPECT_EQ(sim.actions.size(), 16u * 3u);  // an action on every observation but the last
  for (const PolicyAction& a : sim.actions) {
    ASSERT_EQ(a.continuous.size(), 2u);  // the sim's action space
    for (float v : a.continuous) EXPECT_LE(std::abs(v), 1.0f);
  }
  for (std::size_t i = 0; i < report.trials.size(); ++i) {
    const TrialResult& r = report.trials[i];
    EXPECT_EQ(r.trial.reset_seed, sim.resets[i].reset_seed) << i;  // in the plan's order
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ(r.steps, 3);
    EXPECT_EQ(r.success, r.trial.task_id % 2 == 0);
    EXPECT_EQ(r.success_step, r.success ? 3 : 0);
    EXPECT_NEAR(r.final_target_distance, 0.3, 1e-9);  // the last observation's positions
  }
  EXPECT_EQ(report.rule.hold_steps, 10);
  EXPECT_EQ(report.rule.max_steps, 50);
  EXPECT_TRUE(std::filesystem::exists(c.out_dir + "/results.json"));
  EXPECT_TRUE(std::filesystem::exists(c.out_dir + "/trials.csv"));
}

TEST(Evaluator, ASilentSimOrAnotherEnvFailsThatTrialOnly) {
  test::TempDir dir;
  EvalConfig c = randomConfig(dir);
  c.seeds = {0};
  ScriptedSim sim;
  sim.silent_trial = 2;
  const EvalReport report = runEvaluation(c, sim);
  ASSERT_EQ(report.trials.size(), 8u);
  EXPECT_EQ(report.trials[2].error.rfind("timeout at step 1 after", 0), 0u)
      << report.trials[2].error;
  EXPECT_FALSE(report.trials[2].success);
  for (std::size_t i = 0; i < report.trials.size(); ++i)
    if (i != 2) {
      EXPECT_TRUE(report.trials[i].error.empty()) << i;
    }
  EXPECT_FALSE(sim.warnings.empty());  // the failed trial is named

  ScriptedSim other;
  other.env = "pinpad";
  const EvalReport wrong = runEvaluation(c, other);
  for (const TrialResult& r : wrong.trials)
    EXPECT_EQ(r.error, "the sim runs 'pinpad', ~env is 'pointmass'");
}

TEST(Evaluator, ASuccessRuleChangingMidEvaluationIsRefused) {
  test::TempDir dir;
  const EvalConfig c = randomConfig(dir);
  ScriptedSim sim;
  sim.rule_change_trial = 5;
  EXPECT_THROW(runEvaluation(c, sim), LearningError);
  EXPECT_FALSE(std::filesystem::exists(c.out_dir + "/results.json"));  // no report of a mix
}
