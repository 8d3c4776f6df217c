#pragma once

#include <memory>
#include <string>

namespace ssosil_learning {

// Data-parallel training over `workers` processes (libtorch's c10d with the Gloo backend):
// every worker samples the same global batch, embeds and imitates its share of it, and the
// gradients are summed over the workers each step, so N workers take the steps one process
// would (within float rounding). Worker 0 writes the run files and checkpoints; all workers
// resume from the checkpoint worker 0 chose, so run_dir must be one directory they all read.
struct DistributedOptions {
  int workers = 1;  // world size; 1 = no distribution
  int rank = 0;     // this worker, 0 ... workers - 1
  // Rendezvous: "HOST:PORT" (c10d TCPStore served by worker 0; HOST is worker 0's address)
  // or "file:PATH" (c10d FileStore on a file system every worker shares; remove the file
  // before a new run).
  std::string store = "127.0.0.1:29500";
  double timeout_s = 120.0;  // store connection and every collective

  bool enabled() const { return workers > 1; }
  // Throws ConfigError for a world size below 1, a rank outside [0, workers) or a store that
  // is neither HOST:PORT nor file:PATH.
  void validate() const;
};

// The joined workers of a run (defined in the train layer's sources, with torch).
class WorkerGroup;

// Rendezvous and identity check as the Trainer does it, for a caller that runs several
// trainings over one group (the pipeline hands it to each Trainer through TrainerHooks).
// `identity`: what every worker must share, compared with worker 0's.
std::shared_ptr<WorkerGroup> joinWorkers(const DistributedOptions& options,
                                         const std::string& identity);
int workerRank(const WorkerGroup& group);
// Worker 0 publishes `value` under `key`; every other worker returns it, waiting as long as
// it takes while worker 0's store is reachable (a worker 0 that stopped is an error). With
// `last` (worker 0 is about to end) worker 0 returns once every worker has read it.
std::string followWorker0(WorkerGroup& group, const std::string& key, const std::string& value,
                          bool last = false);

}  // namespace ssosil_learning
