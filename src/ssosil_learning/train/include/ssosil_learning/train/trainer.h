#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/distributed/workers.h"

namespace ssosil_learning {

class DemoDataset;
struct LabelSet;

// What one optimisation step did. Loss values are unweighted; total_loss is the weighted
// sum that was minimised.
struct StepMetrics {
  std::int64_t step = 0;         // steps completed, this one included
  std::int64_t total_steps = 0;  // config.steps
  std::string phase;             // config.phase
  double lr = 0.0;
  double total_loss = 0.0;
  // "imitation", "contrastive", "self_supervised", "pseudo_imitation": those that are on.
  std::map<std::string, double> losses;
  double grad_norm = 0.0;  // before clipping
  bool skipped = false;    // non-finite loss: no update was applied
  double step_seconds = 0.0;
  double it_per_s = 0.0;  // smoothed
  double eta_seconds = 0.0;
  double compute_seconds = 0.0;        // training time so far, over all resumes
  double communication_seconds = 0.0;  // of step_seconds, in collectives with the other workers
  std::string checkpoint;              // directory written after this step, if any

  double loss(const std::string& name) const;  // NaN if that loss is off
};

// "teacher step 1200/4000 | total 0.412 imitation 0.103 contrastive 0.031 | 12.3 it/s | ETA 4m10s"
// (then " | saved <checkpoint>" after a step that saved one)
std::string formatMetrics(const StepMetrics& m);

// Which steps are worth a progress line: the first and the last, one that saved a checkpoint
// or skipped its update, and otherwise one per period.
class ProgressThrottle {
 public:
  explicit ProgressThrottle(double period_s) : period_s_(period_s) {}
  bool due(const StepMetrics& m);  // when true, the period starts again

 private:
  double period_s_;
  std::chrono::steady_clock::time_point last_{};
};

// What the caller hands in besides the config.
struct TrainerHooks {
  std::function<void(const std::string&)> log;  // progress notes, warnings; may be empty
  std::string git_commit = "unknown";           // recorded in every checkpoint
  DistributedOptions distributed;               // this process' place in a data-parallel run
  std::shared_ptr<WorkerGroup> group;  // workers already joined (then `distributed` is unused)
};

// What the workers of a data-parallel run must share: `config` but for where and how each
// process runs, the dataset's fingerprint and the labels (Trainer checks it when it joins).
std::string trainingIdentity(const ExperimentConfig& config, const DemoDataset& dataset,
                             const LabelSet& labels);

// Teacher / student training (torch behind a pimpl). Sets torch's thread count and seed
// from the config, writes run_dir/config.yaml, and when config.resume is set and run_dir
// holds a complete checkpoint, continues from it (same step, model and optimizer state;
// batches are a function of (seed, step), so the next step is the one the killed run would
// have taken). As one of several data-parallel workers (hooks.distributed) it joins them in
// the constructor and every step sums their gradients; only worker 0 writes files.
class Trainer {
 public:
  // Loads config.dataset_dir and config.labels_file. Throws ConfigError, DataError,
  // CheckpointError.
  explicit Trainer(const ExperimentConfig& config, const TrainerHooks& hooks = {});
  // With a dataset already in memory (tests, the learner node).
  Trainer(const ExperimentConfig& config, std::shared_ptr<const DemoDataset> dataset,
          const LabelSet& labels, const TrainerHooks& hooks = {});
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  // One optimisation step on a labelled batch (imitation of demo B conditioned on z(A),
  // contrastive on z), the self-supervised batch and the pseudo-pair batch, as configured.
  StepMetrics step();
  // Steps until config.steps or until keep_going returns false (checked after every step).
  // Writes metrics.csv, checkpoints every checkpoint_every steps and when it stops, and
  // plots the loss curves at the end (a failed plot is logged, not thrown).
  void run(const std::function<bool(const StepMetrics&)>& keep_going);

  // Writes a checkpoint of the current step into run_dir (config.run_dir if empty) and
  // returns its directory. Throws CheckpointError.
  std::string saveCheckpoint(const std::string& run_dir = "") const;
  // Continues from a checkpoint dir or a run dir's latest. Throws CheckpointError if the
  // model config or the dataset differ.
  void resume(const std::string& checkpoint);

  // Student: imitation-only pseudo-pairs (episode indices of training demos, e.g. kNN of
  // the teacher's embedding), weighted by loss.pseudo_pair_weight. Not saved in
  // checkpoints: set them again after a resume. Throws DataError for non-training demos.
  void setPseudoPairs(std::vector<std::pair<std::size_t, std::size_t>> pairs);

  // Current z of dataset episodes, row-major [episodes.size() x embeddingDim()] (all
  // episodes if empty); eval mode, no gradients.
  std::vector<float> embed(const std::vector<std::size_t>& episodes = {}) const;
  int embeddingDim() const;

  std::int64_t currentStep() const;
  const ExperimentConfig& config() const;
  const DemoDataset& dataset() const;
  // Episode indices of the training demos: labelled, and unlabelled.
  const std::vector<std::size_t>& labelledEpisodes() const;
  const std::vector<std::size_t>& unlabelledEpisodes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssosil_learning
