#pragma once

#include <string>

namespace ssosil_learning {

// Threads of other processes ready to run now: the median of a few samples of
// /proc/loadavg's running count, less the reader itself. -1 where it cannot be read.
int otherRunnableThreads();

// The warning for a job of `threads` threads on `cores` cores beside `others` runnable
// threads of other processes, or "" when the job fits (or `others` is unknown, -1). Two
// OpenMP threads on one free core wait for each other at every parallel region, so such a
// training runs at a small fraction of its speed instead of half.
std::string oversubscriptionWarning(int threads, int cores, int others);

// oversubscriptionWarning for this machine now; the load is sampled (~80 ms) only for a job
// of two threads or more, the only kind it can warn about.
std::string oversubscriptionWarningNow(int threads);

}  // namespace ssosil_learning
