#include "ssosil_learning/model/checkpoint.h"

#include <filesystem>
#include <sstream>

#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

void checkWrite(bool ok, const std::string& what) {
  if (!ok) throw CheckpointError("cannot write " + what);
}

}  // namespace

std::string writeCheckpoint(const std::string& run_dir, const CheckpointMeta& meta,
                            OneShotModel& model, torch::optim::Optimizer* optimizer) {
  const fs::path run(run_dir);
  const fs::path final_dir = run / checkpointName(meta.step);
  const fs::path tmp_dir = run / (checkpointName(meta.step) + ".tmp");
  std::error_code ec;
  fs::create_directories(run, ec);
  fs::remove_all(tmp_dir, ec);
  checkWrite(fs::create_directories(tmp_dir, ec), tmp_dir.string());
  // Serialized in memory, then written by checked writes: libtorch's file writer throws
  // from its destructor when the disk is full, which ends the process.
  try {
    std::ostringstream model_bytes;
    torch::save(model, model_bytes);
    writeFileChecked((tmp_dir / CHECKPOINT_MODEL_FILE).string(), model_bytes.str());
    if (optimizer) {
      std::ostringstream optim_bytes;
      torch::save(*optimizer, optim_bytes);
      writeFileChecked((tmp_dir / CHECKPOINT_OPTIMIZER_FILE).string(), optim_bytes.str());
    }
    writeCheckpointMeta(meta, (tmp_dir / CHECKPOINT_META_FILE).string());
  } catch (const c10::Error& e) {
    fs::remove_all(tmp_dir, ec);
    throw CheckpointError("cannot write checkpoint " + tmp_dir.string() + ": " +
                          e.what_without_backtrace());
  } catch (const LearningError& e) {
    fs::remove_all(tmp_dir, ec);  // nothing half-written stays; the previous one is intact
    throw CheckpointError(std::string("cannot write checkpoint: ") + e.what());
  }

  // Same step saved twice (e.g. a stop right after a periodic save): replace it.
  if (fs::exists(final_dir, ec)) {
    const fs::path old = run / (checkpointName(meta.step) + ".old");
    fs::remove_all(old, ec);
    fs::rename(final_dir, old, ec);
    fs::remove_all(old, ec);
  }
  fs::rename(tmp_dir, final_dir, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove_all(tmp_dir, ec);
    throw CheckpointError("cannot rename " + tmp_dir.string() + ": " + why);
  }

  const fs::path latest_tmp = run / (std::string(LATEST_CHECKPOINT_LINK) + ".tmp");
  fs::remove(latest_tmp, ec);
  fs::create_directory_symlink(final_dir.filename(), latest_tmp, ec);
  if (ec) {  // no symlinks here: a pointer file, replaced by rename as well
    try {
      writeFileChecked(latest_tmp.string(), final_dir.filename().string() + "\n");
    } catch (const LearningError& e) {
      // The checkpoint is complete; latestCheckpoint finds it without `latest`.
      throw CheckpointError(std::string(e.what()) + " (" + final_dir.string() + " is complete)");
    }
  }
  fs::rename(latest_tmp, run / LATEST_CHECKPOINT_LINK, ec);
  if (ec)
    throw CheckpointError("cannot update " + (run / LATEST_CHECKPOINT_LINK).string() + ": " +
                          ec.message());
  return final_dir.string();
}

void loadModelState(const std::string& checkpoint_dir, OneShotModel& model) {
  const std::string path = (fs::path(checkpoint_dir) / CHECKPOINT_MODEL_FILE).string();
  try {
    torch::load(model, path);
  } catch (const c10::Error& e) {
    throw CheckpointError("cannot load " + path + ": " + e.what_without_backtrace());
  }
}

void loadOptimizerState(const std::string& checkpoint_dir, torch::optim::Optimizer& optimizer) {
  const std::string path = (fs::path(checkpoint_dir) / CHECKPOINT_OPTIMIZER_FILE).string();
  if (!fs::exists(path)) throw CheckpointError("no optimizer state " + path);
  try {
    torch::load(optimizer, path);
  } catch (const c10::Error& e) {
    throw CheckpointError("cannot load " + path + ": " + e.what_without_backtrace());
  }
}

torch::Device parseDevice(const std::string& device) {
  if (device == "cpu") return torch::Device(torch::kCPU);
  if (device.rfind("cuda", 0) == 0) {
    if (!torch::cuda::is_available())
      throw ConfigError("config key 'device': " + device + " requested but CUDA is not available");
    try {
      return torch::Device(device);
    } catch (const c10::Error&) {
    }
  }
  throw ConfigError("config key 'device': unknown device '" + device + "'");
}

}  // namespace ssosil_learning
