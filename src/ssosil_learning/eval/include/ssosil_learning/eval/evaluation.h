#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "ssosil_learning/eval/success_interval.h"

namespace ssosil_learning {

struct EpisodeTruth;
struct LabelSet;

// Closed-loop evaluation: which episodes to run, and what to write afterwards. The episodes
// themselves run against sim_node through ROS (evaluator_node); this part is ROS-free.
struct EvalConfig {
  std::string env = "pointmass";
  // "checkpoint": the one-shot policy of `checkpoints`; "random": uniform random actions
  // (the baseline), no checkpoint needed.
  std::string policy = "checkpoint";
  // One checkpoint for every seed, or one per seed (in `seeds` order).
  std::vector<std::string> checkpoints;
  std::string dataset_dir;
  std::string labels_file;  // its validation + held_out demos condition the policy
  // Non-empty: the demos of this directory condition the policy instead (another
  // demonstrator's, a user's own: conditioningFrom); the labels still say which tasks are
  // held out and which demos the checkpoint trained on.
  std::string demos_dir;
  int trials = 100;  // per seed and per group (training tasks, held-out tasks)
  std::vector<int> seeds = {0, 1, 2};
  std::string out_dir;             // results.md, summary.csv, trials.csv, results.json
  int threads = 1;                 // torch threads of the policy
  std::string precision = "fp32";  // of the policy's forward passes (PolicyRunnerConfig)
  double episode_timeout = 30.0;   // wall seconds one episode may take
  std::string sim_ns = "sim";
  // Rollout videos per group: the first `videos` successful and failed trials of the first
  // seed, written to out_dir/videos/ (0: none). At most `trials`.
  int videos = 0;
  // Demos of the trial's task that condition each trial together (PolicyRunner::setDemos);
  // the first is the one a single-demo evaluation draws, so k = 1 and k > 1 share trials.
  int demos_per_trial = 1;

  void validate() const;  // throws ConfigError naming the key
  // The checkpoint used with seeds[seed_index] ("" for the random policy).
  std::string checkpointFor(std::size_t seed_index) const;
};

// One episode to run.
struct EvalTrial {
  int seed = 0;           // evaluation seed
  int index = 0;          // trial index within (seed, group)
  std::string group;      // "train" or "held_out"
  int task_id = -1;       // the labels file's
  std::string task_name;  // where the labels file names its tasks: the sim resets by this name
  std::string demo_file;  // conditioning demo, relative to the dataset directory
  // Further demos of the task conditioning the trial with demo_file (demos_per_trial > 1),
  // as many as the task has, up to demos_per_trial - 1.
  std::vector<std::string> more_demo_files;
  std::uint32_t reset_seed = 0;
};

// The trials of one evaluation seed: `trials` in the "train" group (tasks of
// labels.validation, cycled in a seeded order so each gets trials / num_tasks episodes,
// each conditioned on a validation demo of its task drawn uniformly) and as many in the
// "held_out" group (labels.held_out, likewise); a group without demos is left out. Reset
// seeds are 1e9 + seed * 1e6 + group * 1e5 + trial (group 0 train, 1 held-out), skipping
// any in `avoid_seeds` (the seeds of the dataset's demos), so the policy never starts from
// a situation it saw in a demo. Deterministic per seed. Throws DataError when the labels
// have no validation demo (the split was made without --validation) and no held-out demo,
// ConfigError when they name their tasks (a labelling page's file: its tasks are not the
// simulator's).
// With demos_per_trial > 1, each trial also gets that many - 1 other demos of its task,
// drawn without replacement from a stream of their own: every other draw stays the same.
std::vector<EvalTrial> planTrials(const LabelSet& labels, int trials, int seed,
                                  const std::set<std::uint32_t>& avoid_seeds = {},
                                  int demos_per_trial = 1);

// `labels` with its conditioning demos replaced by `files` (a directory's bags, with `truth`
// read from their episode info): a demo of one of the labels' held-out tasks goes to
// held_out, one of any other task to validation. Left out, each named with why in
// `left_out`: a demo whose task is unknown or not one of the labels' (where they name their
// tasks, matched by name) and a demo that failed (it does not show its task). Throws
// DataError when `files` and `truth` differ in size or no demo is left.
LabelSet conditioningFrom(const LabelSet& labels, const std::vector<std::string>& files,
                          const std::vector<EpisodeTruth>& truth,
                          std::vector<std::string>* left_out = nullptr);

// Seeds in the names of the labels' bags ("<env>_task<TT>_seed<SSSSSS>.bag"), all sections.
std::set<std::uint32_t> demoSeedsOfLabels(const LabelSet& labels);

// "0,1,2" -> {0, 1, 2}; "a,b" -> {"a", "b"}. Throws ConfigError naming `key`.
std::vector<int> parseIntList(const std::string& key, const std::string& text);
std::vector<std::string> parseStringList(const std::string& text);

struct TrialResult {
  EvalTrial trial;
  bool success = false;
  int steps = 0;
  double seconds = 0.0;
  std::string error;  // non-empty: the episode did not run to its end (counted as failure)
  // Pointmass, from the sim's privileged state (NaN when not seen, and for pinpad): the
  // agent's distance to the target and to the distractor at the last observation, and its
  // closest approach to the target over the episode (m). Where a failed episode ends (near
  // the target, at the distractor, elsewhere) says why it failed.
  double final_target_distance = std::numeric_limits<double>::quiet_NaN();
  double final_distractor_distance = std::numeric_limits<double>::quiet_NaN();
  double min_target_distance = std::numeric_limits<double>::quiet_NaN();
  // The step at which the sim first reported success (0: never). The evaluation runs every
  // episode to the step limit, so this is where an episode that ends on success would end.
  int success_step = 0;
  // The conditioning demo's success rule (DemoEpisode::success_hold_steps).
  int demo_success_hold_steps = 0;
};

// The sim's success rule during the evaluation (from its status messages).
struct SuccessRule {
  int max_steps = 0;
  int hold_steps = 0;   // pointmass: consecutive steps within `radius`; 0 for pinpad
  double radius = 0.0;  // m; 0 for pinpad
};

// Pointmass positions of one observation, in m (x, y on the floor).
struct PointmassPositions {
  double agent_x = 0, agent_y = 0;
  double target_x = 0, target_y = 0;
  double distractor_x = 0, distractor_y = 0;
};

// Notes one observation of `r`'s episode: its distances become the final ones and the
// closest approach is updated.
void notePositions(TrialResult& r, const PointmassPositions& p);

struct GroupRate {
  int trials = 0;
  int successes = 0;
  // Pointmass, beside the success rule, so results under earlier rules stay comparable:
  // trials whose last observation is within the radius ("ends on the target" at the step
  // limit) and trials that ever came within it.
  int ends_on_target = 0;
  int ever_within = 0;
  double rate() const { return trials > 0 ? static_cast<double>(successes) / trials : 0.0; }
  RateInterval interval() const { return wilsonInterval(successes, trials); }
  GroupRate& operator+=(const GroupRate& other);
};

// "87.0 % (87/100, 95 % CI 79.0-92.2 %)"; "n/a" without trials.
std::string successText(const GroupRate& g);

struct SeedResult {
  int seed = 0;
  std::string checkpoint;
  GroupRate train;
  GroupRate held_out;
  double seconds = 0.0;
};

// Mean and sample standard deviation (n - 1; 0 for one value) of per-seed rates.
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
  int n = 0;
};
MeanStd meanStd(const std::vector<double>& values);

struct EvalReport {
  EvalConfig config;
  std::string checkpoint_step;         // per checkpoint, "dir@step", comma separated
  std::string dataset_fingerprint;     // of the labels file (the dataset it was split from)
  std::string checkpoint_fingerprint;  // the dataset the checkpoint(s) trained on
  std::string git_commit;
  std::string started;  // UTC, ISO 8601
  double compute_seconds = 0.0;
  double total_steps = 0.0;
  // The checkpoints are oracles (conditioned on the true task, model.conditioning: task).
  bool oracle = false;
  SuccessRule rule;
  std::vector<std::string> videos;  // written, relative to config.out_dir
  std::vector<SeedResult> seeds;
  std::vector<TrialResult> trials;

  MeanStd train() const;
  MeanStd heldOut() const;  // n = 0 when no held-out trials ran
  // The trials of all seeds together (their interval is the one the results report).
  GroupRate pooledTrain() const;
  GroupRate pooledHeldOut() const;
};

// Aggregates trial results per seed (in config.seeds order); `rule.radius` > 0 also counts
// ends_on_target and ever_within from the trials' distances.
std::vector<SeedResult> aggregate(const EvalConfig& config, const std::vector<TrialResult>& trials,
                                  const SuccessRule& rule = {});
// Trials conditioned on a demo recorded under another hold than `rule`'s (pointmass).
int trialsWithOtherDemoRule(const EvalReport& report);

// results.md (table: train / held-out success, mean ± std over seeds and the pooled trials
// with their 95 % interval, then the per-seed rows and the run's metadata), summary.csv
// (one row per seed plus a "pooled", a "mean" and a "std" row, each carrying the metadata
// columns), trials.csv (one row per episode) and results.json (everything). Returns the
// paths written (results.json last). Throws DataError. In eval_report.cpp.
std::vector<std::string> writeEvalReport(const EvalReport& report);
std::string formatMarkdown(const EvalReport& report);

// Uniform random actions, the baseline: continuous values in [-1, 1] (pointmass) or a class
// in [0, 5) (pinpad).
class RandomPolicy {
 public:
  // action_dim: continuous, values per action (each uniform in [-1, 1]); discrete, the
  // number of moves (each equally likely).
  RandomPolicy(bool discrete, int action_dim, std::uint32_t seed);
  std::vector<float> continuous();
  int discrete();
  bool isDiscrete() const { return discrete_; }

 private:
  bool discrete_;
  int action_dim_;
  std::mt19937 rng_;
};

}  // namespace ssosil_learning
