#pragma once
// Trainer::Impl, private to the train layer: the Trainer's state and the methods its files share.

#include <torch/torch.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/distributed/worker_group.h"
#include "ssosil_learning/model/augment.h"
#include "ssosil_learning/model/batch_tensors.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/train/batch_sampler.h"
#include "ssosil_learning/train/trainer.h"

namespace ssosil_learning {

struct Trainer::Impl {
  ExperimentConfig cfg;
  TrainerHooks hooks;
  std::shared_ptr<const DemoDataset> dataset;
  std::vector<std::size_t> labelled;
  std::vector<std::size_t> unlabelled;
  std::vector<std::size_t> training;  // labelled + unlabelled: the self-supervised pool
  std::set<std::size_t> training_set;

  std::unique_ptr<FrameStore> store;
  std::unique_ptr<TensorBuilder> builder;
  std::unique_ptr<BatchSampler> sampler;
  std::unique_ptr<TaskPairSource> task_pairs;
  std::unique_ptr<PseudoPairSource> pseudo_pairs;
  std::unique_ptr<Augmenter> augmenter;

  torch::Device device{torch::kCPU};
  Precision precision = Precision::Fp32;
  ModelIo io;
  OneShotModel model{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer;
  std::shared_ptr<WorkerGroup> group;  // data-parallel workers, if any

  std::int64_t step = 0;
  std::int64_t saved_step = -1;  // step of the last checkpoint written or resumed from
  bool resumed = false;
  double compute_seconds = 0.0;
  double collective_seconds = 0.0;  // the group's, at the end of the last step
  double ema_step_seconds = 0.0;
  int skipped_in_a_row = 0;

  void log(const std::string& msg) const {
    if (hooks.log) hooks.log(msg);
  }

  // This process writes the run files: the only one, or worker 0.
  bool writer() const { return !group || group->rank() == 0; }

  // The demos of one step and where their rows of z are.
  struct StepBatch {
    std::vector<DemoInput> parts;  // [labelled a | pseudo a | ssl view 1 | ssl view 2]
    PairBatch lab, pse;
    std::vector<float> lab_hue, pse_hue;  // per pair (loss.hue_rotation); empty: none
    std::int64_t pse_z0 = 0, ssl_z0 = 0, ssl_n = 0;
  };

  // z of the step's demos (or of the oracle's task ids). With workers, each embeds its share
  // of the demos and the rows are gathered: `z` is then a leaf whose gradient, summed over
  // the workers, is sent back through this worker's own rows (`local`, from row `local_row`).
  struct Embedding {
    torch::Tensor z, local;
    int64_t local_row = 0;
  };

  // Set-up (trainer.cpp).
  void setUp(const ExperimentConfig& config, const TrainerHooks& trainer_hooks);
  void init(const LabelSet& labels);

  // Batches (trainer_batches.cpp).
  StepBatch sampleBatch(std::int64_t s, bool pseudo, bool ssl, bool oracle);

  // The training step (trainer_step.cpp).
  double lrAt(std::int64_t s) const;
  torch::Tensor lossOf(const StepBatch& b, const torch::Tensor& z, bool pseudo, bool contrastive,
                       bool ssl, StepMetrics& m);
  Embedding embedStep(const StepBatch& b, bool oracle);
  void backward(const torch::Tensor& total, const Embedding& e, StepMetrics& m);
  void applyGradients(std::int64_t s, StepMetrics& m);
  StepMetrics doStep();

  // Checkpoints and resume (trainer_checkpoints.cpp).
  CheckpointMeta meta() const;
  std::string save(const std::string& run_dir);
  CheckpointMeta compatibleMeta(const std::string& dir) const;
  void initFrom(const std::string& path);
  void resumeFrom(const std::string& path);

  // Metrics and the loss plot (trainer_metrics.cpp).
  std::ofstream openCsv() const;
  void writeCsvRow(std::ofstream& out, const StepMetrics& m) const;
  void plot() const;
};

}  // namespace ssosil_learning
