#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <string>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/model/one_shot_model.h"

namespace ssosil_learning {

// meta.yaml of one checkpoint: enough to rebuild the model and to tell where it came from.
struct CheckpointMeta {
  std::int64_t step = 0;
  ExperimentConfig config;  // the resolved config of the run
  ModelIo io;
  std::string dataset_fingerprint;
  std::string labels_file;
  std::string git_commit = "unknown";
  unsigned seed = 0;
  double compute_seconds = 0.0;  // training wall time so far, over all resumes
  std::string created;           // UTC, ISO 8601
};

// Layout:
//   <run_dir>/config.yaml
//   <run_dir>/ckpt_000500/{model.pt, optim.pt, meta.yaml}
//   <run_dir>/latest -> ckpt_000500
// A checkpoint is written into ckpt_000500.tmp/, renamed when complete, and only then does
// `latest` move (a symlink replaced by rename), so a kill never leaves `latest` pointing at
// a partial checkpoint.
std::string checkpointName(std::int64_t step);

// Returns the checkpoint directory written. `optimizer` may be null (no optim.pt).
std::string writeCheckpoint(const std::string& run_dir, const CheckpointMeta& meta,
                            OneShotModel& model, torch::optim::Optimizer* optimizer);

// The last complete checkpoint of a run dir ("" if none): `latest` if it points at a
// complete checkpoint, else the highest-step complete ckpt_* directory.
std::string latestCheckpoint(const std::string& run_dir);
// A checkpoint dir as is, or a run dir's latest. Throws CheckpointError.
std::string resolveCheckpoint(const std::string& path);

CheckpointMeta readCheckpointMeta(const std::string& checkpoint_dir);
void writeCheckpointMeta(const CheckpointMeta& meta, const std::string& path);
void loadModelState(const std::string& checkpoint_dir, OneShotModel& model);
void loadOptimizerState(const std::string& checkpoint_dir, torch::optim::Optimizer& optimizer);

// "cpu", "cuda", "cuda:N". Throws ConfigError (key "device") if unknown or unavailable.
torch::Device parseDevice(const std::string& device);

// Removes all but the newest `keep` complete checkpoints (keep <= 0: keeps all), never the
// one `latest` points at.
void pruneCheckpoints(const std::string& run_dir, int keep);

}  // namespace ssosil_learning
