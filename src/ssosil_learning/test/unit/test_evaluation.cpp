// Evaluation planning and result files (the episodes themselves run in evaluator_node).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bag_fixtures.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/evaluation.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

using namespace ssosil_learning;
namespace fs = std::filesystem;

namespace {

LabelSet exampleLabels() {
  LabelSet l;
  l.env = "pointmass";
  l.dataset_fingerprint = "feedface";
  l.held_out_tasks = {9};
  for (int t = 0; t < 9; ++t) {
    for (int d = 0; d < 4; ++d)
      l.labelled.push_back({"pointmass_task0" + std::to_string(t) + "_seed00" + std::to_string(t) +
                                std::to_string(d) + "0.bag",
                            t});
    for (int d = 0; d < 2; ++d)
      l.validation.push_back({"pointmass_task0" + std::to_string(t) + "_seed00" +
                                  std::to_string(t) + std::to_string(d) + "9.bag",
                              t});
  }
  for (int d = 0; d < 3; ++d)
    l.held_out.push_back({"pointmass_task09_seed0009" + std::to_string(d) + "5.bag", 9});
  return l;
}

// The row of summary.csv whose first cell is `row`, as column -> cell (no quoted commas in
// the rows these tests read).
std::map<std::string, std::string> summaryRow(const std::string& csv, const std::string& row) {
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::istringstream hs(header);
  for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
  while (std::getline(in, line)) {
    if (line.rfind(row + ",", 0) != 0) continue;
    std::map<std::string, std::string> cells;
    std::istringstream ls(line);
    std::size_t i = 0;
    for (std::string f; i < names.size() && std::getline(ls, f, ','); ++i) cells[names[i]] = f;
    return cells;
  }
  return {};
}

}  // namespace

// A labels file that names its tasks (a scene env's, a labelling page's): each trial carries
// the name, by which the sim resets (its own ids may be ordered otherwise).
TEST(Evaluation, TrialsOfNamedTasksCarryTheirNames) {
  LabelSet labels = exampleLabels();
  for (int t = 0; t < 10; ++t) labels.task_names.push_back("task_named_" + std::to_string(t));
  const auto plan = planTrials(labels, 10, 0);
  ASSERT_FALSE(plan.empty());
  for (const EvalTrial& t : plan) EXPECT_EQ(t.task_name, labels.task_names[t.task_id]);
  EXPECT_TRUE(planTrials(exampleLabels(), 10, 0).front().task_name.empty());
}

TEST(Evaluation, PlansBalancedDeterministicTrialsOnUnseenDemos) {
  const LabelSet labels = exampleLabels();
  const auto avoid = demoSeedsOfLabels(labels);
  EXPECT_EQ(avoid.size(), 9u * 6u + 3u);
  const auto plan = planTrials(labels, 100, 0, avoid);
  ASSERT_EQ(plan.size(), 200u);
  const auto again = planTrials(labels, 100, 0, avoid);
  const auto other = planTrials(labels, 100, 1, avoid);
  std::set<std::string> validation, held_out;
  for (const auto& d : labels.validation) validation.insert(d.file);
  for (const auto& d : labels.held_out) held_out.insert(d.file);
  std::map<int, int> per_task;
  std::set<std::uint32_t> reset_seeds;
  bool differs = false;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const EvalTrial& t = plan[i];
    EXPECT_EQ(t.demo_file, again[i].demo_file);
    EXPECT_EQ(t.reset_seed, again[i].reset_seed);
    differs |= t.demo_file != other[i].demo_file || t.task_id != other[i].task_id;
    if (t.group == "train") {
      EXPECT_TRUE(validation.count(t.demo_file)) << t.demo_file;
      EXPECT_NE(t.task_id, 9);
    } else {
      ASSERT_EQ(t.group, "held_out");
      EXPECT_TRUE(held_out.count(t.demo_file)) << t.demo_file;
      EXPECT_EQ(t.task_id, 9);
    }
    // The demo shows the trial's task.
    EXPECT_NE(t.demo_file.find("task0" + std::to_string(t.task_id)), std::string::npos);
    ++per_task[t.task_id];
    EXPECT_FALSE(avoid.count(t.reset_seed));
    EXPECT_TRUE(reset_seeds.insert(t.reset_seed).second) << "reset seed repeated";
  }
  EXPECT_TRUE(differs) << "another seed should plan other trials";
  for (int task = 0; task < 9; ++task) {  // 100 trials over 9 tasks: 11 or 12 each
    EXPECT_GE(per_task[task], 11);
    EXPECT_LE(per_task[task], 12);
  }
  EXPECT_EQ(per_task[9], 100);
  // Reset seeds avoid the demos' own seeds even when they would collide.
  std::set<std::uint32_t> clash = {1000000000u};
  EXPECT_NE(planTrials(labels, 1, 0, clash)[0].reset_seed, 1000000000u);
}

// With several demos per trial, the trials, their first demos and reset seeds are the
// single-demo plan's; the others are distinct demos of the trial's task and group, as many as
// the task has.
TEST(Evaluation, SeveralDemosPerTrialKeepTheSingleDemoPlan) {
  const LabelSet labels = exampleLabels();  // 2 validation demos per task, 3 held-out
  const auto one = planTrials(labels, 30, 0);
  const auto five = planTrials(labels, 30, 0, {}, 5);
  ASSERT_EQ(one.size(), five.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(five[i].demo_file, one[i].demo_file);
    EXPECT_EQ(five[i].task_id, one[i].task_id);
    EXPECT_EQ(five[i].reset_seed, one[i].reset_seed);
    EXPECT_TRUE(one[i].more_demo_files.empty());
    const auto& more = five[i].more_demo_files;
    EXPECT_EQ(more.size(), five[i].group == "train" ? 1u : 2u);  // all the task has
    std::set<std::string> files = {five[i].demo_file};
    for (const auto& f : more) {
      EXPECT_TRUE(files.insert(f).second) << "demo repeated: " << f;
      EXPECT_NE(f.find("task0" + std::to_string(five[i].task_id)), std::string::npos) << f;
    }
  }
  const auto two = planTrials(labels, 30, 0, {}, 2);
  for (const auto& t : two) EXPECT_EQ(t.more_demo_files.size(), 1u);
  EXPECT_THROW(planTrials(labels, 30, 0, {}, 0), ConfigError);
  EvalConfig c;
  c.checkpoints = {"ckpt"};
  c.dataset_dir = "d";
  c.labels_file = "l";
  c.out_dir = "o";
  c.demos_per_trial = 0;
  EXPECT_THROW(c.validate(), ConfigError);
  c.demos_per_trial = 3;
  EXPECT_NO_THROW(c.validate());
  c.policy = "random";
  c.checkpoints.clear();
  EXPECT_THROW(c.validate(), ConfigError);  // the random policy takes no demo
}

// Another directory's demos (another demonstrator's) condition the trials: each successful
// demo of a known task, by the labels' held-out tasks; the trials keep their tasks and
// reset seeds, only the demos change.
TEST(Evaluation, ConditionsOnAnotherDirectorysDemos) {
  const LabelSet labels = exampleLabels();
  std::vector<std::string> files;
  std::vector<EpisodeTruth> truth;
  auto add = [&](const std::string& file, int task, bool success) {
    files.push_back(file);
    EpisodeTruth t;
    t.task_id = task;
    t.success = success;
    truth.push_back(t);
  };
  for (int t = 0; t < 10; ++t)
    for (int d = 0; d < 3; ++d)
      add("pointmass_task0" + std::to_string(t) + "_seed70" + std::to_string(t) +
              std::to_string(d) + ".bag",
          t, true);
  add("pointmass_task03_seed709.bag", 3, false);  // failed: not a demo of its task
  add("rosbag_record_1.bag", -1, true);           // no episode info
  std::vector<std::string> left_out;
  const LabelSet c = conditioningFrom(labels, files, truth, &left_out);
  EXPECT_EQ(c.validation.size(), 27u);
  EXPECT_EQ(c.held_out.size(), 3u);
  for (const LabelledDemo& d : c.held_out) EXPECT_EQ(d.task_id, 9);
  ASSERT_EQ(left_out.size(), 2u);
  EXPECT_NE(left_out[0].find("seed709.bag: it failed"), std::string::npos) << left_out[0];
  EXPECT_NE(left_out[1].find("unknown"), std::string::npos) << left_out[1];
  // The training demos and held-out tasks stay the labels'.
  EXPECT_EQ(c.labelled.size(), labels.labelled.size());
  EXPECT_EQ(c.held_out_tasks, labels.held_out_tasks);

  const auto own = planTrials(labels, 50, 0);
  const auto other = planTrials(c, 50, 0);
  ASSERT_EQ(own.size(), other.size());
  for (std::size_t i = 0; i < own.size(); ++i) {
    EXPECT_EQ(own[i].task_id, other[i].task_id);
    EXPECT_EQ(own[i].reset_seed, other[i].reset_seed);
    EXPECT_NE(other[i].demo_file.find("_seed70"), std::string::npos);
  }

  // Named tasks are matched by name; a name the labels lack is left out.
  LabelSet named = exampleLabels();
  for (int t = 0; t < 10; ++t) named.task_names.push_back("task_" + std::to_string(t));
  for (std::size_t i = 0; i < truth.size(); ++i)
    truth[i].task_name = truth[i].task_id >= 0 ? "task_" + std::to_string(truth[i].task_id) : "";
  truth[0].task_name = "task_nine_of_another_file";
  left_out.clear();
  const LabelSet cn = conditioningFrom(named, files, truth, &left_out);
  EXPECT_EQ(cn.validation.size(), 26u);
  EXPECT_EQ(left_out.size(), 3u);

  for (EpisodeTruth& t : truth) t.success = false;
  EXPECT_THROW(conditioningFrom(labels, files, truth), DataError);
  truth.pop_back();
  EXPECT_THROW(conditioningFrom(labels, files, truth), DataError);
}

TEST(Evaluation, RefusesLabelsWithoutUnseenDemos) {
  LabelSet l = exampleLabels();
  l.validation.clear();
  const auto plan = planTrials(l, 10, 0);
  EXPECT_EQ(plan.size(), 10u);  // held-out only
  l.held_out.clear();
  EXPECT_THROW(planTrials(l, 10, 0), DataError);
  EXPECT_THROW(planTrials(exampleLabels(), 0, 0), ConfigError);
}

TEST(Evaluation, ConfigAndLists) {
  EXPECT_EQ(parseIntList("seeds", "0,1, 2"), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(parseIntList("seeds", "[3]"), (std::vector<int>{3}));
  EXPECT_THROW(parseIntList("seeds", "0,x"), ConfigError);
  EXPECT_EQ(parseStringList("a, b,,c"), (std::vector<std::string>{"a", "b", "c"}));
  EvalConfig c;
  c.checkpoints = {"a"};
  c.dataset_dir = "d";
  c.labels_file = "l";
  c.out_dir = "o";
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.checkpointFor(2), "a");
  c.checkpoints = {"a", "b"};
  EXPECT_THROW(c.validate(), ConfigError);  // 2 checkpoints, 3 seeds
  c.checkpoints = {"a", "b", "c"};
  EXPECT_EQ(c.checkpointFor(1), "b");
  c.policy = "random";
  c.checkpoints.clear();
  EXPECT_NO_THROW(c.validate());
  c.policy = "greedy";
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(Evaluation, MeanStdAndAggregation) {
  const MeanStd m = meanStd({0.5, 0.7, 0.9});
  EXPECT_NEAR(m.mean, 0.7, 1e-12);
  EXPECT_NEAR(m.std, 0.2, 1e-12);  // sample std (n - 1)
  EXPECT_EQ(meanStd({0.4}).std, 0.0);
  EXPECT_EQ(meanStd({}).n, 0);

  EvalConfig c;
  c.seeds = {0, 1};
  c.checkpoints = {"ck"};
  std::vector<TrialResult> trials;
  for (int seed : {0, 1})
    for (int i = 0; i < 4; ++i)
      for (const char* group : {"train", "held_out"}) {
        TrialResult r;
        r.trial.seed = seed;
        r.trial.index = i;
        r.trial.group = group;
        r.success = std::string(group) == "train" ? i < 2 + seed : i == 0;
        r.seconds = 0.5;
        trials.push_back(r);
      }
  const auto seeds = aggregate(c, trials);
  ASSERT_EQ(seeds.size(), 2u);
  EXPECT_EQ(seeds[0].train.trials, 4);
  EXPECT_EQ(seeds[0].train.successes, 2);
  EXPECT_EQ(seeds[1].train.successes, 3);
  EXPECT_EQ(seeds[1].held_out.successes, 1);
  EXPECT_DOUBLE_EQ(seeds[0].seconds, 4.0);
  EXPECT_EQ(seeds[1].checkpoint, "ck");
}

TEST(Evaluation, WritesMarkdownCsvAndJsonWithTheirProvenance) {
  test::TempDir tmp;
  EvalReport r;
  r.config.env = "pointmass";
  r.config.checkpoints = {"/runs/pm"};
  r.config.dataset_dir = "/data/pm";
  r.config.labels_file = "/data/pm/labels.yaml";
  r.config.seeds = {0, 1, 2};
  r.config.trials = 2;
  r.config.out_dir = tmp.file("out");
  r.checkpoint_step = "/runs/pm/ckpt_004000@4000";
  r.dataset_fingerprint = "feedface";
  r.checkpoint_fingerprint = "feedface";
  r.git_commit = "0123abcd";
  r.started = utcNow();
  r.compute_seconds = 12.5;
  for (int seed : {0, 1, 2})
    for (int i = 0; i < 2; ++i) {
      TrialResult t;
      t.trial.seed = seed;
      t.trial.index = i;
      t.trial.group = "train";
      t.trial.task_id = i;
      t.trial.demo_file = "a,\"b\".bag";
      t.success = i == 0 || seed == 2;
      t.steps = 50;
      r.trials.push_back(t);
    }
  r.seeds = aggregate(r.config, r.trials);
  const MeanStd tr = r.train();
  EXPECT_NEAR(tr.mean, (0.5 + 0.5 + 1.0) / 3, 1e-12);
  EXPECT_EQ(r.heldOut().n, 0);
  const auto files = writeEvalReport(r);
  ASSERT_EQ(files.size(), 4u);
  const std::string md = test::readBinary(tmp.file("out/results.md"));
  EXPECT_NE(md.find("66.7 ± 28.9 %"), std::string::npos) << md;
  EXPECT_NE(md.find("| n/a |"), std::string::npos) << md;
  // Every result file but the per-episode trials.csv carries the provenance.
  for (const std::string& f : files) {
    if (fs::path(f).filename() == "trials.csv") continue;
    const std::string text = test::readBinary(f);
    for (const char* needle : {"feedface", "0123abcd", "12.5", "/runs/pm", "/data/pm"})
      EXPECT_NE(text.find(needle), std::string::npos) << f << " lacks " << needle;
  }
  const auto json = nlohmann::json::parse(test::readBinary(tmp.file("out/results.json")));
  EXPECT_EQ(json["seeds"], nlohmann::json({0, 1, 2}));
  EXPECT_TRUE(json["summary"]["held_out"].is_null());
  EXPECT_EQ(json["trials"][0]["demo"], "a,\"b\".bag") << "JSON strings round-trip";
  // Pooled over seeds: 4 of 6 train trials, with their interval.
  const auto& pooled = json["summary"]["train"]["pooled"];
  EXPECT_EQ(pooled["trials"], 6);
  EXPECT_EQ(pooled["successes"], 4);
  const RateInterval ci = wilsonInterval(4, 6);
  EXPECT_DOUBLE_EQ(pooled["ci95"][0].get<double>(), ci.low);
  EXPECT_DOUBLE_EQ(pooled["ci95"][1].get<double>(), ci.high);
  EXPECT_NE(md.find("66.7 ± 28.9 % (4/6, 95 % CI 30.0-90.3 %)"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2/2 (100.0 %; 34.2-100.0 %) |"), std::string::npos) << md;
  const std::string trials = test::readBinary(tmp.file("out/trials.csv"));
  EXPECT_NE(trials.find("\"a,\"\"b\"\".bag\""), std::string::npos) << "CSV fields are quoted";
  const std::string summary = test::readBinary(tmp.file("out/summary.csv"));
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 1 + 3 + 3);
  auto row = summaryRow(summary, "pooled");
  EXPECT_EQ(row["train_trials"], "6");
  EXPECT_EQ(row["train_successes"], "4");
  EXPECT_NEAR(std::stod(row["train_ci_low"]), ci.low, 1e-9);
  EXPECT_NEAR(std::stod(row["train_ci_high"]), ci.high, 1e-9);
  EXPECT_EQ(row["held_out_trials"], "0");
  EXPECT_EQ(row["held_out_ci_low"], "");
  EXPECT_EQ(row["env"], "pointmass") << "the metadata columns line up";
  row = summaryRow(summary, "mean");
  EXPECT_NEAR(std::stod(row["train_success"]), 2.0 / 3, 1e-9);
  EXPECT_EQ(row["env"], "pointmass");
  row = summaryRow(summary, "seed");
  EXPECT_EQ(row["train_success"], "0.5");
  EXPECT_EQ(row["interval"], "wilson 95 %");
}

TEST(Evaluation, RecordsWhereEpisodesEnd) {
  TrialResult t;
  EXPECT_TRUE(std::isnan(t.final_target_distance)) << "unknown until a state is seen";
  PointmassPositions p;
  p.target_x = 0.3;
  p.distractor_x = -0.3;
  p.agent_x = 0.2;  // 0.1 from the target
  notePositions(t, p);
  p.agent_x = -0.2;  // then ends 0.1 from the distractor
  notePositions(t, p);
  EXPECT_NEAR(t.final_target_distance, 0.5, 1e-12);
  EXPECT_NEAR(t.final_distractor_distance, 0.1, 1e-12);
  EXPECT_NEAR(t.min_target_distance, 0.1, 1e-12);

  // Result files: distance columns per trial, and a summary of the failed episodes.
  test::TempDir tmp;
  EvalReport r;
  r.config.env = "pointmass";
  r.config.seeds = {0};
  r.config.trials = 3;
  r.config.out_dir = tmp.file("out");
  for (int i = 0; i < 3; ++i) {
    TrialResult trial = t;
    trial.trial.group = "train";
    trial.trial.index = i;
    trial.success = i == 0;
    if (i == 2) trial.final_target_distance = 0.05;  // failed next to the target
    r.trials.push_back(trial);
  }
  TrialResult pinpad;  // no positions: empty cells
  pinpad.trial.group = "held_out";
  r.trials.push_back(pinpad);
  r.seeds = aggregate(r.config, r.trials);
  writeEvalReport(r);
  const std::string trials = test::readBinary(tmp.file("out/trials.csv"));
  EXPECT_NE(trials.find(",final_target_distance,final_distractor_distance,min_target_distance,"
                        "success_step,demo_success_hold_steps,more_demos\n"),
            std::string::npos);
  EXPECT_NE(trials.find(",0.5,0.1,0.1,0,0,\n"), std::string::npos) << trials;
  EXPECT_NE(trials.find(",,,0,0,\n"), std::string::npos) << trials;
  const std::string md = test::readBinary(tmp.file("out/results.md"));
  // Two failures: one at the distractor (0.5 from the target), one 0.05 from it.
  EXPECT_NE(md.find("| train | 2 | 1 (50.0 %) | 0.275 | 0.100 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| held_out | "), std::string::npos) << "no positions, no row";
}

TEST(Evaluation, ReportsSuccessBesideEarlierRules) {
  // Four trials run to the step limit under "hold 10 steps within 0.1 m": success (met at
  // some step), ends on the target (the old rule), ever within the radius, and one demo
  // recorded under another hold.
  test::TempDir tmp;
  EvalReport r;
  r.config.env = "pointmass";
  r.config.seeds = {0};
  r.config.trials = 4;
  r.config.out_dir = tmp.file("out");
  r.rule.max_steps = 50;
  r.rule.hold_steps = 10;
  r.rule.radius = 0.1;
  struct Case {
    bool success;
    int success_step;
    double final_d, min_d;
    int demo_hold;
  };
  const Case cases[] = {{true, 20, 0.02, 0.01, 10},   // held, stayed: all three
                        {true, 30, 0.40, 0.01, 10},   // held, then left: not "ends on"
                        {false, 0, 0.08, 0.05, 10},   // arrived late: only the old rule
                        {false, 0, 0.50, 0.30, 50}};  // never close; demo of another rule
  for (int i = 0; i < 4; ++i) {
    TrialResult t;
    t.trial.group = "train";
    t.trial.index = i;
    t.success = cases[i].success;
    t.success_step = cases[i].success_step;
    t.final_target_distance = cases[i].final_d;
    t.final_distractor_distance = 1.0;
    t.min_target_distance = cases[i].min_d;
    t.demo_success_hold_steps = cases[i].demo_hold;
    r.trials.push_back(t);
  }
  r.seeds = aggregate(r.config, r.trials, r.rule);
  ASSERT_EQ(r.seeds.size(), 1u);
  EXPECT_EQ(r.seeds[0].train.successes, 2);
  EXPECT_EQ(r.seeds[0].train.ends_on_target, 2);
  EXPECT_EQ(r.seeds[0].train.ever_within, 3);
  EXPECT_EQ(trialsWithOtherDemoRule(r), 1);
  // Without a radius (pinpad) nothing is counted beside success.
  const auto plain = aggregate(r.config, r.trials);
  EXPECT_EQ(plain[0].train.ends_on_target, 0);
  EXPECT_EQ(plain[0].train.ever_within, 0);

  writeEvalReport(r);
  const std::string md = test::readBinary(tmp.file("out/results.md"));
  EXPECT_NE(md.find("| train | 50.0 % | 50.0 % | 75.0 % | 25 |"), std::string::npos) << md;
  EXPECT_NE(md.find("1 trials were conditioned on demos recorded under another success hold"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("10 consecutive steps within 0.1 m of the target, step limit 50"),
            std::string::npos)
      << md;
  const auto json = nlohmann::json::parse(test::readBinary(tmp.file("out/results.json")));
  EXPECT_EQ(json["success_rule"]["success_hold_steps"], 10);
  EXPECT_EQ(json["per_seed"][0]["train"]["ends_on_target"], 2);
  EXPECT_EQ(json["summary"]["train"]["pooled"]["ever_within"], 3);
  const std::string summary = test::readBinary(tmp.file("out/summary.csv"));
  EXPECT_NE(summary.find("max_steps,success_hold_steps,success_radius"), std::string::npos);
}

TEST(Evaluation, RandomPolicyIsSeededAndInRange) {
  RandomPolicy a(false, 2, 7), b(false, 2, 7);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.continuous();
    EXPECT_EQ(x, b.continuous());
    ASSERT_EQ(x.size(), 2u);
    for (float v : x) EXPECT_TRUE(v >= -1.0f && v <= 1.0f);
  }
  RandomPolicy d(true, 5, 3);  // pinpad's five moves
  std::set<int> seen;
  for (int i = 0; i < 200; ++i) seen.insert(d.discrete());
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2, 3, 4}));
  RandomPolicy e(true, 3, 3);  // a scene's table of three moves
  seen.clear();
  for (int i = 0; i < 200; ++i) seen.insert(e.discrete());
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2}));
}
