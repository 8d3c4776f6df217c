#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bag_fixtures.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/pipeline/pipeline.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/relabel/relabeler.h"
#include "ssosil_learning/util/errors.h"
#include "synthetic_data.h"

using namespace ssosil_learning;
namespace fs = std::filesystem;

namespace {

double mean(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  return std::accumulate(v.begin() + begin, v.begin() + end, 0.0) / (end - begin);
}

// What a pipeline run reported, phase by phase.
struct Recorder {
  std::vector<std::string> events;  // "phase:event" except steps
  std::map<std::string, std::vector<StepMetrics>> steps;
  std::function<bool(const PipelineProgress&)> callback(
      std::function<bool(const PipelineProgress&)> stop_when = {}) {
    return [this, stop_when](const PipelineProgress& p) {
      if (p.event == "step") {
        steps[p.phase].push_back(*p.metrics);
      } else {
        events.push_back(p.phase + ":" + p.event);
      }
      return !(stop_when && stop_when(p));
    };
  }
};

PipelineHooks syntheticHooks(const testing_data::Synthetic& data) {
  PipelineHooks h;
  const std::vector<int> tasks = data.tasks;
  h.true_tasks = [tasks](const DemoDataset&) { return tasks; };  // in memory: no bags
  h.git_commit = "feedbeef";
  return h;
}

testing_data::Synthetic fewLabels() {
  testing_data::SyntheticSpec spec;
  spec.labelled_fraction = 0.2;  // 2 labelled + 4 unlabelled demos per task
  return testing_data::makeSynthetic(spec);
}

}  // namespace

TEST(Pipeline, StudentTrainsOnPseudoPairsAndImprovesOnItsStart) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto data = fewLabels();
  ASSERT_EQ(data.labels.unlabelled.size(), 16u);
  test::TempDir dir;
  ExperimentConfig cfg = testing_data::tinyConfig();
  PipelineOptions opts;
  opts.dir = dir.path();
  opts.rounds = 1;
  opts.k = 3;
  opts.teacher_steps = 150;
  opts.student_steps = 150;
  Pipeline pipeline(cfg, opts, data.dataset, data.labels, syntheticHooks(data));
  EXPECT_EQ(pipeline.phaseNames(),
            (std::vector<std::string>{"teacher", "relabel_round_1", "student_1"}));
  EXPECT_EQ(pipeline.trainerConfig("student_1").phase, "student_1");
  EXPECT_EQ(pipeline.trainerConfig("student_1").seed, cfg.seed + 1);

  Recorder rec;
  const PipelineResult result = pipeline.run(rec.callback());
  ASSERT_TRUE(result.complete);
  EXPECT_EQ(rec.events, (std::vector<std::string>{"teacher:start", "teacher:done",
                                                  "relabel_round_1:start", "relabel_round_1:done",
                                                  "student_1:start", "student_1:done"}));
  ASSERT_EQ(result.relabels.size(), 1u);
  EXPECT_EQ(result.relabels[0].num_pairs, 16u * 3u);
  EXPECT_GE(result.relabels[0].tr_score, 0.0);

  // The student: a fresh model, labelled batches plus imitation-only pseudo-pair batches.
  const auto& s = rec.steps["student_1"];
  ASSERT_EQ(s.size(), 150u);
  std::vector<double> pseudo, imitation, contrastive;
  for (const auto& m : s) {
    EXPECT_EQ(m.phase, "student_1");
    EXPECT_FALSE(m.skipped);
    pseudo.push_back(m.loss("pseudo_imitation"));
    imitation.push_back(m.loss("imitation"));
    contrastive.push_back(m.loss("contrastive"));
  }
  EXPECT_TRUE(std::isfinite(pseudo[0]));
  EXPECT_TRUE(std::isfinite(contrastive[0]));
  // Pseudo-pairs of a tiny teacher are partly wrong (another task's actions cannot be
  // imitated), so that loss falls less than the labelled one.
  std::vector<double> total;
  for (const auto& m : s) total.push_back(m.total_loss);
  EXPECT_LT(mean(total, 130, 150), 0.7 * mean(total, 0, 20))
      << mean(total, 0, 20) << " -> " << mean(total, 130, 150);
  EXPECT_LT(mean(imitation, 130, 150), 0.5 * mean(imitation, 0, 20))
      << mean(imitation, 0, 20) << " -> " << mean(imitation, 130, 150);
  EXPECT_LT(mean(pseudo, 130, 150), 0.9 * mean(pseudo, 0, 20))
      << mean(pseudo, 0, 20) << " -> " << mean(pseudo, 130, 150);
  // It starts from scratch: its first loss is far above where the teacher ended.
  const auto& t = rec.steps["teacher"];
  ASSERT_EQ(t.size(), 150u);
  EXPECT_GT(imitation[0], 2.0 * t.back().loss("imitation"));

  for (const char* f :
       {"pipeline.yaml", "teacher/phase.yaml", "teacher/embeddings.csv", "teacher/latest",
        "relabel_round_1/relabel.yaml", "relabel_round_1/pseudo_pairs.csv", "student_1/phase.yaml",
        "student_1/embeddings.csv", "student_1/metrics.csv"})
    EXPECT_TRUE(fs::exists(dir.file(f))) << f;
  ASSERT_EQ(result.phases.size(), 3u);
  EXPECT_EQ(result.phases[2].step, 150);
  EXPECT_FALSE(result.phases[2].tr_scores.empty());
  EXPECT_EQ(result.phases[2].tr_scores.back().first, 23);  // 200 capped at 24 demos - 1

  // Re-running skips every finished phase.
  Recorder again;
  const PipelineResult second = pipeline.run(again.callback());
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(again.events, (std::vector<std::string>{"teacher:skipped", "relabel_round_1:skipped",
                                                    "student_1:skipped"}));
  EXPECT_TRUE(again.steps.empty());
  EXPECT_EQ(second.relabels[0].pairs, result.relabels[0].pairs);
  std::cout << "student total " << mean(total, 0, 20) << " -> " << mean(total, 130, 150)
            << ", imitation " << mean(imitation, 0, 20) << " -> " << mean(imitation, 130, 150)
            << ", pseudo_imitation " << mean(pseudo, 0, 20) << " -> " << mean(pseudo, 130, 150)
            << ", pseudo-pair precision " << result.relabels[0].tr_score << ", "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s\n";
}

TEST(Pipeline, ResumesAnInterruptedStudentThenRunsMoreRounds) {
  const auto data = fewLabels();
  test::TempDir dir;
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.checkpoint_every = 20;
  PipelineOptions opts;
  opts.dir = dir.path();
  opts.rounds = 1;
  opts.k = 3;
  opts.teacher_steps = 100;
  opts.student_steps = 60;
  {
    Pipeline pipeline(cfg, opts, data.dataset, data.labels, syntheticHooks(data));
    Recorder rec;
    std::string summary_while_running;
    const auto result = pipeline.run(rec.callback([&](const PipelineProgress& p) {
      const bool stop = p.phase == "student_1" && p.event == "step" && p.metrics->step == 30;
      if (stop) summary_while_running = test::readBinary(dir.file("pipeline.yaml"));
      return stop;
    }));
    // While the student trains, pipeline.yaml already lists the phases that ended.
    const YAML::Node running = YAML::Load(summary_while_running);
    EXPECT_EQ(running["status"].as<std::string>(), "running");
    ASSERT_EQ(running["phases"].size(), 2u);
    EXPECT_EQ(running["phases"][0]["phase"].as<std::string>(), "teacher");
    EXPECT_EQ(running["phases"][1]["phase"].as<std::string>(), "relabel_round_1");
    EXPECT_FALSE(result.complete);
    EXPECT_EQ(rec.events.back(), "student_1:stopped");
    EXPECT_FALSE(fs::exists(dir.file("student_1/phase.yaml")));
    EXPECT_TRUE(fs::exists(dir.file("student_1/ckpt_000030/model.pt")));
  }
  {
    Pipeline pipeline(cfg, opts, data.dataset, data.labels, syntheticHooks(data));
    Recorder rec;
    const auto result = pipeline.run(rec.callback());
    EXPECT_TRUE(result.complete);
    EXPECT_EQ(rec.events, (std::vector<std::string>{"teacher:skipped", "relabel_round_1:skipped",
                                                    "student_1:start", "student_1:done"}));
    ASSERT_EQ(rec.steps["student_1"].size(), 30u);
    EXPECT_EQ(rec.steps["student_1"].front().step, 31);  // the step after the checkpoint
    // The pseudo-pairs were set again after the resume.
    EXPECT_TRUE(std::isfinite(rec.steps["student_1"].front().loss("pseudo_imitation")));
  }
  // Two rounds: student_1's encoder relabels round 2.
  opts.rounds = 2;
  {
    Pipeline pipeline(cfg, opts, data.dataset, data.labels, syntheticHooks(data));
    Recorder rec;
    const auto result = pipeline.run(rec.callback());
    EXPECT_TRUE(result.complete);
    EXPECT_EQ(rec.events, (std::vector<std::string>{"teacher:skipped", "relabel_round_1:skipped",
                                                    "student_1:skipped", "relabel_round_2:start",
                                                    "relabel_round_2:done", "student_2:start",
                                                    "student_2:done"}));
    ASSERT_EQ(result.relabels.size(), 2u);
    EXPECT_EQ(result.relabels[1].teacher_checkpoint,
              fs::path(dir.file("student_1/ckpt_000060")).lexically_normal().string());
    EXPECT_EQ(rec.steps["student_2"].front().phase, "student_2");
  }
  // Settings that shape the results cannot change under an existing pipeline dir.
  for (const char* change : {"k", "selection"}) {
    PipelineOptions o = opts;
    if (std::string(change) == "k")
      o.k = 4;
    else
      o.selection = "mutual";
    Pipeline changed(cfg, o, data.dataset, data.labels, syntheticHooks(data));
    try {
      changed.run();
      ADD_FAILURE() << "a changed " << change << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("other settings"), std::string::npos) << e.what();
    }
  }
  // A dir made before a config key existed (here: the key removed from its settings) still
  // resumes while the key keeps its default, and is refused once the key is set.
  const std::string summary_file = dir.file("pipeline.yaml");
  YAML::Node summary = YAML::LoadFile(summary_file);
  ASSERT_TRUE(summary["settings"]["config"]["loss"]["augment"]["noise_std"]);
  summary["settings"]["config"]["loss"]["augment"].remove("noise_std");
  std::ofstream(summary_file) << YAML::Dump(summary) << "\n";
  {
    PipelineOptions o = opts;
    o.rounds = 2;
    Recorder rec;
    EXPECT_NO_THROW(
        Pipeline(cfg, o, data.dataset, data.labels, syntheticHooks(data)).run(rec.callback()));
    EXPECT_TRUE(rec.steps.empty());
    summary = YAML::LoadFile(summary_file);
    summary["settings"]["config"]["loss"]["augment"].remove("noise_std");
    std::ofstream(summary_file) << YAML::Dump(summary) << "\n";
    ExperimentConfig set = cfg;
    set.loss.augment.noise_std = 8.0;
    EXPECT_THROW(Pipeline(set, o, data.dataset, data.labels, syntheticHooks(data)).run(),
                 ConfigError);
  }
  // The finished two-round dir run again: it trains nothing, or it is refused naming `key`.
  const auto expectResumedOrRefusedNaming = [&](const std::string& key) {
    PipelineOptions o = opts;
    o.rounds = 2;
    Recorder rec;
    if (key.empty()) {
      EXPECT_NO_THROW(
          Pipeline(cfg, o, data.dataset, data.labels, syntheticHooks(data)).run(rec.callback()));
      EXPECT_TRUE(rec.steps.empty());
      return;
    }
    try {
      Pipeline(cfg, o, data.dataset, data.labels, syntheticHooks(data)).run();
      ADD_FAILURE() << "a changed " << key << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  // A dir made before a key was removed (loss.imitation, always on now) resumes while it
  // records the value the code keeps, and is refused, naming the key, otherwise.
  for (const bool recorded : {true, false}) {
    summary = YAML::LoadFile(summary_file);
    summary["settings"]["config"]["loss"]["imitation"] = recorded;
    std::ofstream(summary_file) << YAML::Dump(summary) << "\n";
    expectResumedOrRefusedNaming(recorded ? "" : "loss.imitation");
  }
  // A dir made before some relabel settings were recorded resumes while they keep their
  // defaults (and in any key order), and is refused, naming the setting, when one differs.
  for (const bool differs : {false, true}) {
    summary = YAML::LoadFile(summary_file);
    summary["settings"]["config"]["loss"].remove("imitation");
    for (const char* key : {"selection", "min_confidence", "label_clusters", "ivf_lists"})
      ASSERT_TRUE(summary["settings"].remove(key)) << key;
    if (differs) summary["settings"]["ivf_probe"] = 3;
    std::ofstream(summary_file) << YAML::Dump(summary) << "\n";
    expectResumedOrRefusedNaming(differs ? "ivf_probe" : "");
  }
}

namespace {

// A pipeline in dir with 20 teacher and 10 student steps.
PipelineOptions shortRun(const std::string& dir, int rounds, int k) {
  PipelineOptions opts;
  opts.dir = dir;
  opts.rounds = rounds;
  opts.k = k;
  opts.teacher_steps = 20;
  opts.student_steps = 10;
  return opts;
}

}  // namespace

// Self pairs: every unlabelled demo conditions the imitation of its own actions.
TEST(Pipeline, SelfPairsPairEveryUnlabelledDemoWithItself) {
  const auto data = fewLabels();
  test::TempDir dir;
  PipelineOptions opts = shortRun(dir.path(), 1, 3);
  opts.selection = "self";
  Pipeline pipeline(testing_data::tinyConfig(), opts, data.dataset, data.labels,
                    syntheticHooks(data));
  Recorder rec;
  const auto result = pipeline.run(rec.callback());
  ASSERT_TRUE(result.complete);
  ASSERT_EQ(result.relabels.size(), 1u);
  const RelabelResult& r = result.relabels[0];
  EXPECT_EQ(r.num_pairs, data.labels.unlabelled.size());
  EXPECT_EQ(r.num_covered, data.labels.unlabelled.size());
  for (const auto& [a, b] : r.pairs) EXPECT_EQ(a, b);
  EXPECT_DOUBLE_EQ(r.tr_score, 1.0);
  ASSERT_EQ(rec.steps["student_1"].size(), 10u);
  EXPECT_TRUE(std::isfinite(rec.steps["student_1"].back().loss("pseudo_imitation")));
}

// Pseudo-labels from round 2: student_2 trains on the round's pseudo_labels.yaml (with one
// cluster every unlabelled demo takes the labelled demos' majority task), round 1 as before.
TEST(Pipeline, PseudoLabelledRoundTrainsItsStudentOnThePseudoLabels) {
  const auto data = fewLabels();
  test::TempDir dir;
  PipelineOptions opts = shortRun(dir.path(), 2, 3);
  opts.selection = "self";
  opts.label_clusters = 1;
  Pipeline pipeline(testing_data::tinyConfig(), opts, data.dataset, data.labels,
                    syntheticHooks(data));
  const auto result = pipeline.run({});
  ASSERT_TRUE(result.complete);
  ASSERT_EQ(result.relabels.size(), 2u);
  EXPECT_TRUE(result.relabels[0].labels_file.empty());  // round 1: pairs only
  EXPECT_EQ(result.relabels[0].num_pairs, data.labels.unlabelled.size());
  const RelabelResult& r2 = result.relabels[1];
  EXPECT_EQ(r2.num_pseudo_labelled, data.labels.unlabelled.size());
  EXPECT_TRUE(r2.pairs.empty());
  const LabelSet pseudo = LabelSet::load(r2.labels_file);
  EXPECT_TRUE(pseudo.unlabelled.empty());
  EXPECT_EQ(pseudo.labelled.size(), data.labels.labelled.size() + data.labels.unlabelled.size());
  EXPECT_EQ(pseudo.validation.size(), data.labels.validation.size());
  const YAML::Node phase = YAML::LoadFile(dir.file("student_2/phase.yaml"));
  EXPECT_EQ(phase["labels_file"].as<std::string>(), r2.labels_file);
  EXPECT_NE(YAML::LoadFile(dir.file("student_1/phase.yaml"))["labels_file"].as<std::string>(),
            r2.labels_file);
  // Resumed, the round is read back with its labels file.
  Pipeline again(testing_data::tinyConfig(), opts, data.dataset, data.labels, syntheticHooks(data));
  EXPECT_EQ(again.run({}).relabels[1].labels_file, r2.labels_file);

  PipelineOptions one_round = shortRun(dir.file("one"), 1, 3);
  one_round.label_clusters = 4;
  try {
    Pipeline p(testing_data::tinyConfig(), one_round, data.dataset, data.labels);
    ADD_FAILURE() << "label_clusters with one round not refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rounds must be >= 2"), std::string::npos) << e.what();
  }
}

// Warm start: each student's trainer starts from the encoder that relabelled its round;
// student overrides change the students' config only.
TEST(Pipeline, WarmStartedStudentsStartFromTheirTeacher) {
  const auto data = fewLabels();
  test::TempDir dir;
  PipelineOptions opts = shortRun(dir.path(), 2, 3);
  opts.warm_start = true;
  opts.student_overrides = {"optim.lr=0.0005"};
  Pipeline pipeline(testing_data::tinyConfig(), opts, data.dataset, data.labels,
                    syntheticHooks(data));
  EXPECT_DOUBLE_EQ(pipeline.trainerConfig("student_2").optim.lr, 0.0005);
  EXPECT_DOUBLE_EQ(pipeline.trainerConfig("teacher").optim.lr, testing_data::tinyConfig().optim.lr);
  EXPECT_EQ(pipeline.trainerConfig("teacher").init_checkpoint, "");
  EXPECT_EQ(pipeline.trainerConfig("student_1").init_checkpoint, dir.file("teacher"));
  EXPECT_EQ(pipeline.trainerConfig("student_2").init_checkpoint, dir.file("student_1"));
  std::vector<std::string> logs;
  PipelineHooks hooks = syntheticHooks(data);
  hooks.log = [&](const std::string& m) { logs.push_back(m); };
  ASSERT_TRUE(
      Pipeline(testing_data::tinyConfig(), opts, data.dataset, data.labels, hooks).run().complete);
  for (const char* prev : {"teacher", "student_1"})
    EXPECT_TRUE(std::any_of(logs.begin(), logs.end(), [&](const std::string& m) {
      return m.find("weights from " + dir.file(prev)) != std::string::npos;
    })) << prev;
  EXPECT_EQ(YAML::LoadFile(dir.file("student_2/config.yaml"))["init_checkpoint"].as<std::string>(),
            dir.file("student_1"));
  // A from-scratch run, or other student overrides, is another experiment: not continued
  // in this directory.
  PipelineOptions other = opts;
  other.warm_start = false;
  EXPECT_THROW(Pipeline(testing_data::tinyConfig(), other, data.dataset, data.labels).run(),
               ConfigError);
  other = opts;
  other.student_overrides = {"optim.lr=0.001"};
  EXPECT_THROW(Pipeline(testing_data::tinyConfig(), other, data.dataset, data.labels).run(),
               ConfigError);
  // A bad student override is refused before anything trains.
  other.dir = dir.file("bad");
  other.student_overrides = {"loss.no_such_weight=1"};
  EXPECT_THROW(Pipeline(testing_data::tinyConfig(), other, data.dataset, data.labels), ConfigError);
  EXPECT_FALSE(fs::exists(dir.file("bad/teacher")));
}

TEST(Pipeline, StoppingRuleEndsTheRoundsWhenValidationRetrievalStalls) {
  const auto data = fewLabels();
  // Every other unlabelled demo becomes a validation demo, with its task.
  LabelSet labels = data.labels;
  labels.unlabelled.clear();
  for (std::size_t i = 0; i < data.labels.unlabelled.size(); ++i) {
    const std::string& f = data.labels.unlabelled[i];
    if (i % 2 == 0)
      labels.validation.push_back({f, data.tasks[data.dataset->findEpisode(f)]});
    else
      labels.unlabelled.push_back(f);
  }
  test::TempDir dir;
  PipelineOptions opts = shortRun(dir.path(), 3, 2);
  opts.stop_on_validation_tr = true;
  Pipeline pipeline(testing_data::tinyConfig(), opts, data.dataset, labels, syntheticHooks(data));
  const auto result = pipeline.run();
  ASSERT_TRUE(result.complete);
  std::vector<double> tr;  // teacher, student_1, ...
  for (const auto& p : result.phases)
    if (p.phase == "teacher" || p.phase.rfind("student_", 0) == 0) tr.push_back(p.validation_tr);
  ASSERT_GE(tr.size(), 2u);
  for (double v : tr) EXPECT_TRUE(v >= 0 && v <= 1) << v;
  // A round follows a student only when it retrieved better than its teacher.
  for (std::size_t r = 1; r + 1 < tr.size(); ++r) EXPECT_GT(tr[r], tr[r - 1]) << "student_" << r;
  const std::size_t students = tr.size() - 1;
  if (students < 3) {
    EXPECT_LE(tr.back(), tr[tr.size() - 2]);
    EXPECT_NE(result.stopped_by_rule.find("not above"), std::string::npos);
  } else {
    EXPECT_TRUE(result.stopped_by_rule.empty()) << result.stopped_by_rule;
  }
  const YAML::Node summary = YAML::LoadFile(result.summary_file);
  EXPECT_EQ(summary["stopped_by_rule"].as<std::string>(), result.stopped_by_rule);
  EXPECT_TRUE(summary["phases"][0]["validation_tr1"]);
  // The selected policy: the first student with the highest validation TR@1, never the
  // teacher.
  const std::size_t best = std::max_element(tr.begin() + 1, tr.end()) - tr.begin();
  EXPECT_EQ(result.selected, "student_" + std::to_string(best));
  EXPECT_EQ(summary["selected"]["phase"].as<std::string>(), result.selected);
  EXPECT_NEAR(summary["selected"]["validation_tr1"].as<double>(), tr[best], 1e-6);
  EXPECT_NE(summary["selected"]["checkpoint"].as<std::string>().find(result.selected),
            std::string::npos);
  EXPECT_EQ(summary["selected"]["by"].as<std::string>(), "validation TR@1");
  // Every label the run read: the labelled demos and, as the rule read them, the validation
  // demos; the fraction is of the training tasks' demos.
  const std::size_t n_lab = labels.labelled.size(), n_val = labels.validation.size();
  const std::size_t n_all = n_lab + n_val + labels.unlabelled.size();
  const YAML::Node used = summary["labels_used"];
  EXPECT_EQ(used["labelled"].as<std::size_t>(), n_lab);
  EXPECT_EQ(used["validation"].as<std::size_t>(), n_val);
  EXPECT_EQ(used["total"].as<std::size_t>(), n_lab + n_val);
  EXPECT_EQ(used["training_demos"].as<std::size_t>(), n_all);
  EXPECT_NEAR(used["fraction"].as<double>(), double(n_lab + n_val) / n_all, 1e-9);
  EXPECT_EQ(used["unpaired_tasks"].size(), 0u);
  // The same command again retrains nothing and stops at the same round.
  Recorder rec;
  const auto again =
      Pipeline(testing_data::tinyConfig(), opts, data.dataset, labels, syntheticHooks(data))
          .run(rec.callback());
  EXPECT_TRUE(rec.steps.empty());
  EXPECT_EQ(again.phases.size(), result.phases.size());
  EXPECT_EQ(again.stopped_by_rule, result.stopped_by_rule);
  EXPECT_EQ(again.selected, result.selected);

  // Without rounds the teacher is the policy.
  PipelineOptions teacher_only = opts;
  teacher_only.dir = dir.file("teacher_only");
  teacher_only.rounds = 0;
  teacher_only.stop_on_validation_tr = false;
  const PipelineResult alone =
      Pipeline(testing_data::tinyConfig(), teacher_only, data.dataset, labels).run();
  EXPECT_EQ(alone.selected, "teacher");
  // Without the rule no validation label decides anything: the labelled ones are the budget.
  const YAML::Node alone_summary = YAML::LoadFile(alone.summary_file);
  EXPECT_EQ(alone_summary["selected"]["by"].as<std::string>(), "last phase");
  EXPECT_EQ(alone_summary["labels_used"]["validation"].as<std::size_t>(), 0u);
  EXPECT_EQ(alone_summary["labels_used"]["validation_read_by"].as<std::string>(), "none");
  EXPECT_NEAR(alone_summary["labels_used"]["fraction"].as<double>(), double(n_lab) / n_all, 1e-9);

  // The rule needs validation demos and a number of rounds.
  opts.dir = dir.file("other");
  EXPECT_THROW(Pipeline(testing_data::tinyConfig(), opts, data.dataset, data.labels), ConfigError);
  opts.rounds = 0;
  EXPECT_THROW(Pipeline(testing_data::tinyConfig(), opts, data.dataset, labels), ConfigError);
}

TEST(Pipeline, RefusesWhatCannotWork) {
  const auto data = fewLabels();
  test::TempDir dir;
  PipelineOptions opts;
  opts.dir = dir.path();
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.loss.pseudo_pair_weight = 0;
  EXPECT_THROW(Pipeline(cfg, opts, data.dataset, data.labels), ConfigError);
  cfg = testing_data::tinyConfig();
  opts.k = 0;
  EXPECT_THROW(Pipeline(cfg, opts, data.dataset, data.labels), ConfigError);
  opts.k = 3;
  opts.selection = "nearest";
  EXPECT_THROW(Pipeline(cfg, opts, data.dataset, data.labels), ConfigError);
  opts.selection = "propagation";
  opts.min_confidence = 1.5;
  EXPECT_THROW(Pipeline(cfg, opts, data.dataset, data.labels), ConfigError);
  opts.min_confidence = 0.0;
  opts.dir = "";
  EXPECT_THROW(Pipeline(cfg, opts, data.dataset, data.labels), ConfigError);
}

TEST(Pipeline, EveryDemoLabelledTrainsTheTeacherAndSkipsTheRounds) {
  const auto data = fewLabels();
  LabelSet all = data.labels;
  for (const std::string& f : all.unlabelled)
    all.labelled.push_back({f, data.tasks[data.dataset->findEpisode(f)]});
  all.unlabelled.clear();
  test::TempDir dir;
  PipelineOptions opts;
  opts.dir = dir.path();
  opts.rounds = 2;
  opts.teacher_steps = 5;
  std::vector<std::string> lines;
  PipelineHooks hooks = syntheticHooks(data);
  hooks.log = [&](const std::string& l) { lines.push_back(l); };
  Pipeline pipeline(testing_data::tinyConfig(), opts, data.dataset, all, hooks);
  EXPECT_EQ(pipeline.phaseNames(), std::vector<std::string>{"teacher"});
  const auto result = pipeline.run();
  ASSERT_TRUE(result.complete);
  ASSERT_EQ(result.phases.size(), 1u);
  EXPECT_EQ(result.phases[0].phase, "teacher");
  bool said = false;
  for (const std::string& l : lines)
    said = said || l.find(
                       "leave no unlabelled demo: the teacher trains and the 2 relabel "
                       "round(s) are skipped") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_EQ(YAML::LoadFile(result.summary_file)["status"].as<std::string>(), "complete");
}

// Labels chosen without knowing the tasks may miss one: it trains from its unlabelled demos,
// named in the log and pipeline.yaml.
TEST(Pipeline, ATaskWithoutALabelledPairTrainsOnAndIsNamed) {
  const auto data = fewLabels();
  LabelSet labels = data.labels;
  const int lonely = labels.labelled.front().task_id;
  for (auto it = labels.labelled.begin(); it != labels.labelled.end();)
    if (it->task_id == lonely && it != labels.labelled.begin()) {
      labels.unlabelled.push_back(it->file);
      it = labels.labelled.erase(it);
    } else {
      ++it;
    }
  test::TempDir dir;
  std::vector<std::string> lines;
  PipelineHooks hooks = syntheticHooks(data);
  hooks.log = [&](const std::string& l) { lines.push_back(l); };
  const auto result =
      Pipeline(testing_data::tinyConfig(), shortRun(dir.path(), 1, 2), data.dataset, labels, hooks)
          .run();
  ASSERT_TRUE(result.complete);
  EXPECT_EQ(result.selected, "student_1");  // the last phase: no rule
  const YAML::Node used = YAML::LoadFile(result.summary_file)["labels_used"];
  ASSERT_EQ(used["unpaired_tasks"].size(), 1u);
  EXPECT_EQ(used["unpaired_tasks"][0].as<int>(), lonely);
  const std::string warning =
      "warning: no labelled pair for task " + std::to_string(lonely) + " (1 labelled)";
  EXPECT_TRUE(std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
    return l.find(warning) != std::string::npos;
  }));
}

TEST(Pipeline, AFailedRunSaysSoInItsSummary) {
  const auto data = fewLabels();
  test::TempDir dir;
  PipelineOptions opts;
  opts.dir = dir.path();
  opts.teacher_steps = 5;
  // The teacher's run dir cannot be made: a file is in the way.
  std::ofstream(dir.file("teacher")) << "not a directory";
  Pipeline pipeline(testing_data::tinyConfig(), opts, data.dataset, data.labels,
                    syntheticHooks(data));
  std::string error;
  try {
    pipeline.run();
  } catch (const std::exception& e) {
    error = e.what();
  }
  ASSERT_FALSE(error.empty()) << "the run must fail";
  const YAML::Node summary = YAML::LoadFile(dir.file("pipeline.yaml"));
  EXPECT_EQ(summary["status"].as<std::string>(), "failed");
  EXPECT_EQ(summary["error"].as<std::string>(), error);
}

// The true tasks of unlabelled demos must not reach training: two bag datasets identical
// except for the task ids in the unlabelled bags' episode info (and status) give identical
// pseudo-pairs and bit-identical teacher and student losses and embeddings. Using an
// unlabelled demo's true task anywhere in training (pairs, batches, seeds) would break it.
TEST(Pipeline, UnlabelledTrueTasksNeverReachTraining) {
  const int tasks = 4, per_task = 6, labelled_per_task = 2;
  test::TempDir root;
  LabelSet labels;
  labels.env = "pointmass";
  labels.held_out_tasks = {4, 5, 6, 7, 8, 9};  // pointmass has 10 tasks; these demos use 4
  const auto writeDataset = [&](const std::string& name, bool permute_unlabelled) {
    const std::string dir = root.file(name);
    fs::create_directories(dir);
    labels.labelled.clear();
    labels.unlabelled.clear();
    int n = 0;
    for (int task = 0; task < tasks; ++task)
      for (int d = 0; d < per_task; ++d, ++n) {
        char file[32];
        std::snprintf(file, sizeof(file), "demo_%03d.bag", n);
        test::FixtureEpisode e;
        e.width = e.height = 16;
        e.steps = 8;
        e.seed = static_cast<std::uint32_t>(n);
        e.compression = "none";  // equal sizes on disk, so equal fingerprints
        const bool labelled = d < labelled_per_task;
        e.task_id = labelled || !permute_unlabelled ? task : (task + 1 + d % 3) % tasks;
        test::writeDemoBag(dir + "/" + file, e);
        if (labelled)
          labels.labelled.push_back({file, task});
        else
          labels.unlabelled.push_back(file);
      }
    return dir;
  };
  const auto a = std::make_shared<DemoDataset>(DemoDataset::load(writeDataset("a", false)));
  const auto b = std::make_shared<DemoDataset>(DemoDataset::load(writeDataset("b", true)));
  ASSERT_NE(readTrueTasks(*a), readTrueTasks(*b));  // the ground truth does differ
  EXPECT_EQ(a->fingerprint(), b->fingerprint());

  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.env = "pointmass";
  PipelineOptions opts;
  opts.rounds = 1;
  opts.k = 3;
  opts.teacher_steps = 25;
  opts.student_steps = 25;
  const auto run = [&](const std::shared_ptr<DemoDataset>& dataset, const std::string& name,
                       Recorder& rec) {
    opts.dir = root.file(name);
    Pipeline pipeline(cfg, opts, dataset, labels);  // ground truth read from the bags
    const PipelineResult r = pipeline.run(rec.callback());
    EXPECT_TRUE(r.complete);
    return r;
  };
  Recorder rec_a, rec_b;
  const PipelineResult ra = run(a, "run_a", rec_a);
  const PipelineResult rb = run(b, "run_b", rec_b);

  ASSERT_EQ(ra.relabels.size(), 1u);
  EXPECT_EQ(ra.relabels[0].num_pairs, 16u * 3u);
  EXPECT_EQ(ra.relabels[0].pairs, rb.relabels[0].pairs);
  for (const std::string phase : {"teacher", "student_1"}) {
    const auto& sa = rec_a.steps[phase];
    const auto& sb = rec_b.steps[phase];
    ASSERT_EQ(sa.size(), 25u) << phase;
    ASSERT_EQ(sb.size(), 25u) << phase;
    for (std::size_t i = 0; i < sa.size(); ++i) {
      EXPECT_EQ(sa[i].total_loss, sb[i].total_loss) << phase << " step " << i + 1;
      EXPECT_EQ(sa[i].losses, sb[i].losses) << phase << " step " << i + 1;
    }
  }
  EXPECT_TRUE(std::isfinite(rec_a.steps["student_1"].back().loss("pseudo_imitation")));
  const Embedder ea(root.file("run_a/student_1"), 2), eb(root.file("run_b/student_1"), 2);
  EXPECT_EQ(ea.embed(*a), eb.embed(*b));  // bit-identical
  // Only evaluation saw the difference: scores are computed from each dataset's own truth.
  std::cout << "pseudo-pair precision a " << ra.relabels[0].tr_score << ", b "
            << rb.relabels[0].tr_score << "\n";
}
