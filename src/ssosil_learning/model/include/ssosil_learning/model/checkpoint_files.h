#pragma once

#include <cstdint>
#include <string>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/model/model_io.h"

namespace ssosil_learning {

// A checkpoint on disk, the one place that names its files (torch-free: checkpoint.h writes
// and loads the tensors). Layout:
//   <run_dir>/config.yaml
//   <run_dir>/ckpt_000500/{model.pt, optim.pt, meta.yaml}
//   <run_dir>/latest -> ckpt_000500
// A checkpoint is written into ckpt_000500.tmp/, renamed when complete, and only then does
// `latest` move (a symlink replaced by rename), so a kill never leaves `latest` pointing at
// a partial checkpoint.
constexpr const char* RUN_CONFIG_FILE = "config.yaml";
constexpr const char* CHECKPOINT_MODEL_FILE = "model.pt";
constexpr const char* CHECKPOINT_OPTIMIZER_FILE = "optim.pt";
constexpr const char* CHECKPOINT_META_FILE = "meta.yaml";
constexpr const char* LATEST_CHECKPOINT_LINK = "latest";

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

std::string checkpointName(std::int64_t step);  // "ckpt_000500"

// A complete checkpoint directory: its meta.yaml and model.pt are there.
bool isCheckpointDir(const std::string& dir);
// The last complete checkpoint of a run dir ("" if none): `latest` if it points at a
// complete checkpoint, else the highest-step complete ckpt_* directory.
std::string latestCheckpoint(const std::string& run_dir);
// A checkpoint dir, or a run dir with a complete checkpoint.
bool hasCheckpoint(const std::string& path);
// A checkpoint dir as is, or a run dir's latest. Throws CheckpointError, naming the file a
// checkpoint dir lacks.
std::string resolveCheckpoint(const std::string& path);

// Throws CheckpointError naming the file.
CheckpointMeta readCheckpointMeta(const std::string& checkpoint_dir);
void writeCheckpointMeta(const CheckpointMeta& meta, const std::string& path);

// Removes all but the newest `keep` complete checkpoints (keep <= 0: keeps all), never the
// one `latest` points at.
void pruneCheckpoints(const std::string& run_dir, int keep);

}  // namespace ssosil_learning
