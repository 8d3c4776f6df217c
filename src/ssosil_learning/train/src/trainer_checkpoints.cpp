// Checkpoints: writing one, checking it fits this run, starting or resuming from it.
#include "trainer_impl.h"

#include <torch/torch.h>

#include <filesystem>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

CheckpointMeta Trainer::Impl::meta() const {
  CheckpointMeta meta;
  meta.step = step;
  meta.config = cfg;
  meta.io = io;
  meta.dataset_fingerprint = dataset->fingerprint();
  meta.labels_file = cfg.labels_file;
  meta.git_commit = hooks.git_commit;
  meta.seed = cfg.seed;
  meta.compute_seconds = compute_seconds;
  return meta;
}

std::string Trainer::Impl::save(const std::string& run_dir) {
  const std::string dir = run_dir.empty() ? cfg.run_dir : run_dir;
  if (dir.empty()) throw CheckpointError("cannot save a checkpoint: run_dir is unset");
  const std::string written = writeCheckpoint(dir, meta(), model, optimizer.get());
  if (dir == cfg.run_dir) saved_step = step;
  pruneCheckpoints(dir, cfg.keep_checkpoints);
  return written;
}

// The checkpoint's meta, after checking that its model can continue in this run.
CheckpointMeta Trainer::Impl::compatibleMeta(const std::string& dir) const {
  const CheckpointMeta m = readCheckpointMeta(dir);
  if (m.config.model != cfg.model)
    throw CheckpointError("checkpoint " + dir +
                          ": its model config differs from this run's (use a new run_dir)");
  if (m.io.image_size != io.image_size || m.io.discrete != io.discrete ||
      m.io.action_dim != io.action_dim || m.io.num_classes != io.num_classes ||
      m.io.num_tasks != io.num_tasks)
    throw CheckpointError("checkpoint " + dir + ": image size or action space differ");
  if (!m.dataset_fingerprint.empty() && m.dataset_fingerprint != dataset->fingerprint())
    throw CheckpointError("checkpoint " + dir + " was trained on dataset " + m.dataset_fingerprint +
                          ", this run's is " + dataset->fingerprint());
  return m;
}

// Weights only: the optimizer, the step and the compute time start afresh.
void Trainer::Impl::initFrom(const std::string& path) {
  const std::string dir = resolveCheckpoint(path);
  compatibleMeta(dir);
  loadModelState(dir, model);
  model->to(device);
  log(cfg.phase + ": weights from " + dir);
}

void Trainer::Impl::resumeFrom(const std::string& path) {
  const std::string dir = resolveCheckpoint(path);
  const CheckpointMeta m = compatibleMeta(dir);
  loadModelState(dir, model);
  model->to(device);
  if (fs::exists(fs::path(dir) / "optim.pt")) {
    loadOptimizerState(dir, *optimizer);
  } else {
    log("warning: " + dir + " has no optimizer state; Adam restarts");
  }
  step = m.step;
  compute_seconds = m.compute_seconds;
  saved_step = step;
  resumed = true;
  ema_step_seconds = 0;
  log(cfg.phase + ": resumed from " + dir + " at step " + std::to_string(step));
}

}  // namespace ssosil_learning
