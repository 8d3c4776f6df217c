#include "ssosil_learning/relabel/embedder.h"

#include <torch/torch.h>

#include <numeric>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/model/batch_tensors.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/process_heap.h"

namespace ssosil_learning {

struct Embedder::Impl {
  std::string dir;
  CheckpointMeta meta;
  torch::Device device{torch::kCPU};
  OneShotModel model{nullptr};
};

Embedder::Embedder(const std::string& checkpoint, int threads) : impl_(std::make_unique<Impl>()) {
  if (threads > 0) torch::set_num_threads(threads);
  keepFreedHeapMemory();
  impl_->dir = resolveCheckpoint(checkpoint);
  impl_->meta = readCheckpointMeta(impl_->dir);
  // Embedding is cheap: fall back to the CPU when the training device is not here.
  try {
    impl_->device = parseDevice(impl_->meta.config.device);
  } catch (const ConfigError&) {
    impl_->device = torch::Device(torch::kCPU);
  }
  impl_->model = OneShotModel(impl_->meta.config.model, impl_->meta.io);
  // The arithmetic the model was trained in, where this CPU has it: the two agree within
  // bf16's rounding, so embedding a bf16 checkpoint in fp32 elsewhere is no error.
  if (impl_->device.is_cpu() && impl_->meta.config.precision != "fp32")
    impl_->model->setPrecision(resolvePrecision("auto"));
  loadModelState(impl_->dir, impl_->model);
  impl_->model->to(impl_->device);
  impl_->model->eval();
}

Embedder::~Embedder() = default;

std::vector<float> Embedder::embed(const DemoDataset& dataset,
                                   const std::vector<std::size_t>& episodes) const {
  const ModelIo& io = impl_->meta.io;
  if (dataset.discreteActions() != io.discrete ||
      (!io.discrete && dataset.actionDim() != io.action_dim))
    throw DataError("dataset " + dataset.dir() + " (" + dataset.env() +
                    ") does not match the action space of checkpoint " + impl_->dir);
  std::vector<std::size_t> which = episodes;
  if (which.empty()) {
    which.resize(dataset.numEpisodes());
    std::iota(which.begin(), which.end(), 0);
  }
  for (std::size_t e : which)
    if (e >= dataset.numEpisodes()) throw DataError("embed: episode index out of range");
  const FrameStore store(dataset, io.image_size);
  const TensorBuilder builder(store, impl_->meta.config.model);
  return embedEpisodes(impl_->model, builder, which, impl_->device);
}

int Embedder::dim() const { return impl_->meta.config.model.embedding_dim; }
std::int64_t Embedder::step() const { return impl_->meta.step; }
const std::string& Embedder::checkpointDir() const { return impl_->dir; }
const ExperimentConfig& Embedder::config() const { return impl_->meta.config; }

}  // namespace ssosil_learning
