#pragma once
// The c10d process group of data-parallel workers (Gloo), for the training and relabel code.

#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "ssosil_learning/distributed/workers.h"

namespace ssosil_learning {

class WorkerGroup {
 public:
  // Rendezvous through the store, then checks that every worker trains the same thing:
  // `identity` (the config's lines that must agree, the dataset fingerprint, the labels) is
  // compared with worker 0's, and any difference refuses the run on every worker, naming the
  // first differing line. Throws LearningError when the store does not answer in time.
  WorkerGroup(const DistributedOptions& options, const std::string& identity);
  ~WorkerGroup();

  int rank() const { return options_.rank; }
  int size() const { return options_.workers; }

  // In place, summed over the workers.
  void allReduceSum(std::vector<torch::Tensor>& tensors, const std::string& what);
  // The rows of every worker's `local`, in rank order ([sum of rows, ...]); each worker's row
  // count is `counts[rank]`.
  torch::Tensor allGatherRows(const torch::Tensor& local, const std::vector<std::int64_t>& counts,
                              const std::string& what);
  // Worker 0's `bytes` on every worker.
  std::string broadcastBytes(const std::string& bytes, const std::string& what);
  // Time spent in allReduceSum, allGatherRows and broadcastBytes so far.
  double collectiveSeconds() const { return collective_seconds_; }
  // Worker 0's `value` on every worker; the others wait up to the store timeout, or with
  // `patient` as long as the store answers. `last`: worker 0 returns only once every worker
  // has read it (it is about to end, and its store with it).
  std::string agree(const std::string& key, const std::string& value, bool patient = false,
                    bool last = false);

 private:
  [[noreturn]] void lost(const std::string& what, const std::exception& e) const;

  DistributedOptions options_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int agreements_ = 0;
  double collective_seconds_ = 0.0;
};

// Rows [begin, end) of `rows` that worker `rank` of `workers` takes (contiguous, sizes differ
// by at most one).
std::pair<std::int64_t, std::int64_t> shardOf(std::int64_t rows, int rank, int workers);

}  // namespace ssosil_learning
