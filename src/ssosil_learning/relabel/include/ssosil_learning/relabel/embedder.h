#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"

namespace ssosil_learning {

class DemoDataset;

// Demo encoder of a trained checkpoint, torch-free to callers: demos -> z.
class Embedder {
 public:
  // `checkpoint`: a checkpoint directory or a run directory (its latest). threads > 0 sets
  // torch's thread count; 0 leaves it as the entry point set it. Throws CheckpointError.
  explicit Embedder(const std::string& checkpoint, int threads = 0);
  ~Embedder();
  Embedder(const Embedder&) = delete;
  Embedder& operator=(const Embedder&) = delete;

  // z of the given episodes (all if empty), row-major [N x dim()], unit length: the space
  // the contrastive loss shapes and the policy is conditioned on. Frames are resized to
  // the model's image size if needed. Throws DataError if the dataset's env or action
  // space does not match the checkpoint's.
  std::vector<float> embed(const DemoDataset& dataset,
                           const std::vector<std::size_t>& episodes = {}) const;

  int dim() const;
  std::int64_t step() const;
  const std::string& checkpointDir() const;
  const ExperimentConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Trajectory retrieval score TR@k: for every item with a task >= 0, the share of its k
// nearest neighbours (L2, itself excluded; neighbours drawn from all items with a task
// >= 0) that have its task, averaged over those items. k is capped at N - 1. Brute force.
// Returns one score per k.
std::vector<double> retrievalScores(const std::vector<float>& embeddings, int dim,
                                    const std::vector<int>& tasks, const std::vector<int>& ks);
double retrievalScore(const std::vector<float>& embeddings, int dim, const std::vector<int>& tasks,
                      int k);

}  // namespace ssosil_learning
