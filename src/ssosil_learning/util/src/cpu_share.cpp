#include "ssosil_learning/util/cpu_share.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace ssosil_learning {

namespace {

int runningNow() {  // "0.52 0.58 0.59 3/412 1234": the 4th field's first number
  std::ifstream in("/proc/loadavg");
  std::string load1, load5, load15, running;
  if (!(in >> load1 >> load5 >> load15 >> running)) return -1;
  try {
    return std::stoi(running.substr(0, running.find('/')));
  } catch (const std::exception&) {
    return -1;
  }
}

}  // namespace

int otherRunnableThreads() {
  // A few samples 20 ms apart: one sample catches short-lived processes and the spinning
  // tail of this process's own OpenMP threads.
  std::vector<int> samples;
  for (int i = 0; i < 5; ++i) {
    if (i > 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const int n = runningNow();
    if (n < 0) return -1;
    samples.push_back(n);
  }
  std::nth_element(samples.begin(), samples.begin() + 2, samples.end());
  return std::max(0, samples[2] - 1);
}

std::string oversubscriptionWarning(int threads, int cores, int others) {
  if (threads < 2 || cores <= 0 || others < 0 || threads + others <= cores) return "";
  const int free_cores = std::max(0, cores - others);
  return std::to_string(threads) + " threads asked for, but " + std::to_string(others) +
         " other thread(s) are running on this machine's " + std::to_string(cores) +
         " cores, leaving " + std::to_string(free_cores) +
         ": threads sharing a core wait for each other at every step (a 2-thread training "
         "beside one other job ran at 0.3-0.6 it/s instead of 6-7 on 2 cores); set threads=" +
         std::to_string(std::max(1, free_cores)) + " or run it alone";
}

std::string oversubscriptionWarningNow(int threads) {
  if (threads < 2) return "";
  return oversubscriptionWarning(threads, static_cast<int>(std::thread::hardware_concurrency()),
                                 otherRunnableThreads());
}

}  // namespace ssosil_learning
