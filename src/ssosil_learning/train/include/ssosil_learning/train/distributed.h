#pragma once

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

}  // namespace ssosil_learning
