#pragma once

#include <torch/torch.h>

#include <string>

#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/model/one_shot_model.h"

namespace ssosil_learning {

// The tensors of a checkpoint (checkpoint_files.h names its files and reads its meta.yaml).

// Returns the checkpoint directory written. `optimizer` may be null (no optim.pt).
std::string writeCheckpoint(const std::string& run_dir, const CheckpointMeta& meta,
                            OneShotModel& model, torch::optim::Optimizer* optimizer);

void loadModelState(const std::string& checkpoint_dir, OneShotModel& model);
void loadOptimizerState(const std::string& checkpoint_dir, torch::optim::Optimizer& optimizer);

// "cpu", "cuda", "cuda:N". Throws ConfigError (key "device") if unknown or unavailable.
torch::Device parseDevice(const std::string& device);

}  // namespace ssosil_learning
