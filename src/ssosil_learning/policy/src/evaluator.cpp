#include "ssosil_learning/policy/evaluator.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/eval/rollout_video.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {
namespace {

using Clock = EvalPort::Clock;

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? "," : "") + items[i];
  return out;
}

std::string progressText(const std::map<std::string, GroupRate>& so_far) {
  std::string out;
  for (const auto& [group, g] : so_far)
    out += (out.empty() ? "" : ", ") + group + " " + successText(g);
  return out;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f s", s);
  return buf;
}

class Evaluation {
 public:
  Evaluation(const EvalConfig& config, EvalPort& port) : config_(config), port_(port) {}

  EvalReport run() {
    const auto t0 = Clock::now();
    EvalReport report;
    report.config = config_;
    report.started = utcNow();
    report.git_commit = sourceGitCommit();

    const LabelSet labels = LabelSet::load(config_.labels_file);
    if (!labels.env.empty() && labels.env != config_.env)
      throw ConfigError("~env is '" + config_.env + "' but labels file " + config_.labels_file +
                        " is for '" + labels.env + "'");
    report.dataset_fingerprint = labels.dataset_fingerprint;
    DemoDataset demos;
    const LabelSet conditioning = conditioningLabels(labels, demos);
    // Trials start from no situation of a training demo nor of a conditioning demo.
    std::set<std::uint32_t> avoid = demoSeedsOfLabels(labels);
    for (std::uint32_t s : demoSeedsOfLabels(conditioning)) avoid.insert(s);

    space_ = port_.connect();
    for (std::size_t si = 0; si < config_.seeds.size(); ++si) {
      const int seed = config_.seeds[si];
      if (config_.policy == "checkpoint")
        useCheckpoint(config_.checkpointFor(si), seed, labels, report);
      // Videos of the first seed's trials only: one seed shows what the rollouts look like.
      VideoQuota videos(si == 0 ? config_.videos : 0);
      runSeed(seed, planTrials(conditioning, config_.trials, seed, avoid, config_.demos_per_trial),
              demos, videos, report);
    }
    report.checkpoint_step = joined(steps_);
    report.checkpoint_fingerprint = joined(fingerprints_);
    report.rule = rule_;
    report.seeds = aggregate(config_, report.trials, rule_);
    if (const int other = trialsWithOtherDemoRule(report))
      port_.warn(std::to_string(other) +
                 " trials were conditioned on demos recorded under another success hold than "
                 "the sim's " +
                 std::to_string(rule_.hold_steps) + " steps");
    report.compute_seconds = secondsSince(t0);
    for (const std::string& path : writeEvalReport(report)) port_.info("wrote " + path);
    port_.info("all seeds: train " + successText(report.pooledTrain()) + ", held_out " +
               successText(report.pooledHeldOut()));
    return report;
  }

 private:
  // The policy of each seed's checkpoint, loaded when it changes; the report names the
  // checkpoints used.
  void useCheckpoint(const std::string& checkpoint, int seed, const LabelSet& labels,
                     EvalReport& report) {
    if (checkpoint == loaded_) return;
    PolicyRunnerConfig rc;
    rc.checkpoint = checkpoint;
    rc.env = config_.env;
    rc.threads = config_.threads;
    rc.precision = config_.precision;
    runner_ = std::make_unique<PolicyRunner>(rc);
    loaded_ = checkpoint;
    report.oracle = runner_->isOracle();
    const CheckpointSummary cs = runner_->checkpoint();
    steps_.push_back(cs.dir + "@" + std::to_string(cs.step));
    if (!cs.dataset_fingerprint.empty() && std::find(fingerprints_.begin(), fingerprints_.end(),
                                                     cs.dataset_fingerprint) == fingerprints_.end())
      fingerprints_.push_back(cs.dataset_fingerprint);
    if (!labels.dataset_fingerprint.empty() && !cs.dataset_fingerprint.empty() &&
        labels.dataset_fingerprint != cs.dataset_fingerprint)
      port_.warn("checkpoint " + cs.dir + " was trained on dataset " + cs.dataset_fingerprint +
                 ", the labels file is of " + labels.dataset_fingerprint);
    port_.info("seed " + std::to_string(seed) + ": checkpoint " + cs.dir + " (step " +
               std::to_string(cs.step) + ", " + std::to_string(runner_->numThreads()) +
               " threads)");
  }

  // The labels whose validation and held_out demos condition the trials, with those demos
  // loaded into `demos`: the labels' own, or with demos_dir every demo of that directory
  // that shows its task.
  LabelSet conditioningLabels(const LabelSet& labels, DemoDataset& demos) const {
    if (config_.demos_dir.empty()) {
      demos = loadConditioningDemos(labels);
      return labels;
    }
    demos = DemoDataset::load(config_.demos_dir);
    if (demos.env() != config_.env)
      throw DataError("demos " + config_.demos_dir + " are '" + demos.env() + "', ~env is '" +
                      config_.env + "'");
    std::vector<std::string> files;
    for (std::size_t i = 0; i < demos.numEpisodes(); ++i) files.push_back(demos.episode(i).file);
    std::vector<std::string> left_out;
    LabelSet conditioning = conditioningFrom(labels, files, readEpisodeTruth(demos), &left_out);
    for (std::size_t i = 0; i < left_out.size() && i < 5; ++i)
      port_.warn("not conditioning on " + left_out[i]);
    port_.info(std::to_string(conditioning.validation.size()) + " training-task and " +
               std::to_string(conditioning.held_out.size()) + " held-out conditioning demos from " +
               config_.demos_dir + " (" + std::to_string(left_out.size()) + " left out)");
    return conditioning;
  }

  // Only the demos kept out of training are read (and only for the one-shot policy).
  DemoDataset loadConditioningDemos(const LabelSet& labels) const {
    if (config_.policy != "checkpoint") return DemoDataset();
    DatasetLoadOptions options;
    for (const auto& d : labels.validation) options.only_files.push_back(d.file);
    for (const auto& d : labels.held_out) options.only_files.push_back(d.file);
    if (options.only_files.empty())
      throw DataError("labels file " + config_.labels_file +
                      " has no validation or held-out demos to condition on");
    DemoDataset demos = DemoDataset::load(config_.dataset_dir, options);
    if (demos.env() != config_.env)
      throw DataError("dataset " + config_.dataset_dir + " is '" + demos.env() + "', ~env is '" +
                      config_.env + "'");
    port_.info(std::to_string(demos.numEpisodes()) + " conditioning demos from " +
               config_.dataset_dir);
    return demos;
  }

  void runSeed(int seed, const std::vector<EvalTrial>& plan, const DemoDataset& demos,
               VideoQuota& videos, EvalReport& report) {
    const auto seed_t0 = Clock::now();
    auto last_log = Clock::now();
    std::map<std::string, GroupRate> so_far;
    std::size_t done = 0;
    const std::string label = "seed " + std::to_string(seed);
    for (const EvalTrial& trial : plan) {
      if (port_.interrupted()) throw LearningError("interrupted");
      std::unique_ptr<RolloutVideo> video;
      if (videos.open(trial.group)) video = videoFor(trial, demos);
      TrialResult r = runTrial(trial, demos, video.get());
      if (video && r.error.empty() && videos.take(trial.group, r.success))
        writeVideo(*video, trial, r, report);
      report.total_steps += r.steps;
      GroupRate& g = so_far[trial.group];
      g.successes += r.success ? 1 : 0;
      g.trials += 1;
      if (!r.error.empty())
        port_.warn(label + " " + trial.group + " trial " + std::to_string(trial.index) + " (task " +
                   std::to_string(trial.task_id) + "): " + r.error);
      report.trials.push_back(std::move(r));
      ++done;
      if (secondsSince(last_log) > 10.0) {
        last_log = Clock::now();
        port_.info(label + ": " + std::to_string(done) + "/" + std::to_string(plan.size()) +
                   " trials, " + progressText(so_far));
      }
    }
    port_.info(label + " done in " + seconds(secondsSince(seed_t0)) + ": " + progressText(so_far));
  }

  // A video of the trial, with its conditioning demo's frames (none for the random policy).
  std::unique_ptr<RolloutVideo> videoFor(const EvalTrial& trial, const DemoDataset& demos) const {
    auto video = std::make_unique<RolloutVideo>(demos.imageWidth(), demos.imageHeight());
    const long e = demos.findEpisode(trial.demo_file);
    if (runner_ && e >= 0)
      for (int t = 0; t < demos.episode(static_cast<std::size_t>(e)).num_frames; ++t)
        video->addDemoFrame(demos.frame(static_cast<std::size_t>(e), t));
    return video;
  }

  // A video that cannot be written is a warning: the evaluation's results matter more.
  void writeVideo(const RolloutVideo& video, const EvalTrial& trial, const TrialResult& r,
                  EvalReport& report) {
    const std::string name = "videos/" + videoFileName(trial, r.success);
    const std::string caption = "task " + std::to_string(trial.task_id) + ": " +
                                (r.success ? "success at step " + std::to_string(r.success_step)
                                           : "failure (" + std::to_string(r.steps) + " steps)");
    try {
      video.write(config_.out_dir + "/" + name, caption, 10.0);
      report.videos.push_back(name);
    } catch (const std::exception& e) {
      port_.warn(e.what());
    }
  }

  // Conditions the policy on the trial's demos, or seeds the random baseline.
  void condition(const EvalTrial& trial, const DemoDataset& demos, TrialResult& r,
                 std::unique_ptr<RandomPolicy>& random) {
    if (!runner_) {
      random = std::make_unique<RandomPolicy>(space_.discrete, space_.dim,
                                              trial.reset_seed ^ 0x9e3779b9u);
      return;
    }
    std::vector<std::string> files = {trial.demo_file};
    files.insert(files.end(), trial.more_demo_files.begin(), trial.more_demo_files.end());
    std::vector<std::size_t> episodes;
    for (const auto& f : files) {
      const long e = demos.findEpisode(f);
      if (e < 0) throw DataError("demo " + f + " is not in the dataset");
      episodes.push_back(static_cast<std::size_t>(e));
    }
    runner_->setDemos(demos, episodes);
    r.demo_success_hold_steps = demos.episode(episodes[0]).success_hold_steps;
    runner_->resetEpisode();
  }

  TrialResult runTrial(const EvalTrial& trial, const DemoDataset& demos, RolloutVideo* video) {
    TrialResult r;
    r.trial = trial;
    const auto t0 = Clock::now();
    std::unique_ptr<RandomPolicy> random;
    try {
      condition(trial, demos, r, random);
    } catch (const std::exception& e) {
      r.error = e.what();
      return r;
    }
    if (!port_.reset(trial, &r.error)) return r;
    const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(config_.episode_timeout));
    std::uint32_t expected_step = 0;
    TrialObservation obs;
    while (true) {
      if (!port_.observe(expected_step, deadline, &obs)) {
        r.error = "timeout at step " + std::to_string(expected_step) + " after " +
                  std::to_string(config_.episode_timeout) + " s";
        r.steps = static_cast<int>(expected_step);
        break;
      }
      if (obs.positions) notePositions(r, *obs.positions);
      if (video && obs.rgb && obs.width == video->width() && obs.height == video->height())
        video->addFrame(obs.rgb);
      if (obs.success && r.success_step == 0) r.success_step = static_cast<int>(obs.step);
      if (obs.done) {
        noteRule(obs.rule);  // once per trial: every status carries the rule
        r.success = obs.success;
        r.steps = static_cast<int>(obs.step);
        break;
      }
      if (obs.env != config_.env) {
        r.error = "the sim runs '" + obs.env + "', ~env is '" + config_.env + "'";
        return r;
      }
      PolicyAction a;
      if (runner_) {
        a = runner_->act(obs.rgb, obs.width, obs.height);
        if (!a) {
          r.error = "act failed at step " + std::to_string(obs.step) + ": " + a.error;
          r.steps = static_cast<int>(obs.step);
          break;
        }
      } else if (random->isDiscrete()) {
        a.discrete = true;
        a.index = random->discrete();
      } else {
        a.continuous = random->continuous();
      }
      port_.act(a);
      expected_step = obs.step + 1;
    }
    r.seconds = secondsSince(t0);
    return r;
  }

  // The sim's success rule, as its status reports it; a change mid-evaluation is an error.
  void noteRule(const SuccessRule& rule) {
    if (rule_.max_steps == 0) {
      rule_ = rule;
    } else if (rule.max_steps != rule_.max_steps || rule.hold_steps != rule_.hold_steps ||
               rule.radius != rule_.radius) {
      throw LearningError("the sim's success rule changed during the evaluation");
    }
  }

  const EvalConfig& config_;
  EvalPort& port_;
  EvalPort::ActionSpace space_;
  SuccessRule rule_;
  std::unique_ptr<PolicyRunner> runner_;
  std::string loaded_;
  std::vector<std::string> steps_, fingerprints_;
};

}  // namespace

EvalReport runEvaluation(const EvalConfig& config, EvalPort& port) {
  return Evaluation(config, port).run();
}

}  // namespace ssosil_learning
