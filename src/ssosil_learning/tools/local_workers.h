#pragma once

// Starts the other workers of a data-parallel run on this host: this program again, with the
// same arguments and `--rank R` for R = 1 ... workers-1 (this process is worker 0).

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "ssosil_learning/util/errors.h"

extern char** environ;

namespace ssosil_learning {
namespace cli {

class LocalWorkers {
 public:
  LocalWorkers(int argc, char** argv, int workers) {
    for (int rank = 1; rank < workers; ++rank) {
      std::vector<std::string> args(argv, argv + argc);
      args.push_back("--rank");
      args.push_back(std::to_string(rank));
      std::vector<char*> c_args;
      for (auto& a : args) c_args.push_back(a.data());
      c_args.push_back(nullptr);
      pid_t pid = 0;
      const int err =
          ::posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, c_args.data(), environ);
      if (err != 0) {
        stopAll();
        throw LearningError("cannot start worker " + std::to_string(rank) + ": " +
                            std::strerror(err));
      }
      pids_.push_back(pid);
    }
  }
  // Stops workers still running (this one failed).
  ~LocalWorkers() { stopAll(); }

  // Waits for every worker; throws naming the first that failed.
  void wait() {
    std::string failed;
    for (std::size_t i = 0; i < pids_.size(); ++i) {
      int status = 0;
      while (::waitpid(pids_[i], &status, 0) < 0 && errno == EINTR) {
      }
      if ((!WIFEXITED(status) || WEXITSTATUS(status) != 0) && failed.empty())
        failed = "worker " + std::to_string(i + 1) + " failed (" +
                 (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                    : "signal " + std::to_string(WTERMSIG(status))) +
                 ")";
    }
    pids_.clear();
    if (!failed.empty()) throw LearningError(failed);
  }

 private:
  void stopAll() {
    for (pid_t pid : pids_) ::kill(pid, SIGTERM);
    for (pid_t pid : pids_) {
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    pids_.clear();
  }

  std::vector<pid_t> pids_;
};

// The other workers when this process is to start them (DistributedCliOptions::startsTheOthers),
// else none.
inline std::unique_ptr<LocalWorkers> startLocalWorkers(bool starts_the_others, int argc,
                                                       char** argv, int workers) {
  if (!starts_the_others) return nullptr;
  return std::make_unique<LocalWorkers>(argc, argv, workers);
}

}  // namespace cli
}  // namespace ssosil_learning
