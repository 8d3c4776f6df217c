#pragma once

// What train and pipeline share: the experiment config from --config, a few named options
// for its keys (--dataset, --labels, --seed, ...) and repeatable --set overrides; and the
// Ctrl-C flag both poll between steps (the trainer checkpoints, the same command resumes).

#include <atomic>
#include <csignal>
#include <list>
#include <string>
#include <utility>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/distributed/workers.h"
#include "ssosil_learning/util/errors.h"
#include "tool_cli.h"

namespace ssosil_learning {
namespace cli {

class ConfigOptions {
 public:
  explicit ConfigOptions(CLI::App& app) : app_(app) {
    app.add_option("--config", path_, "experiment config (YAML)")->required();
  }
  // `--<flag> VALUE` sets config key `key`.
  void addNamed(const char* flag, const char* key, const std::string& description) {
    named_.emplace_back(key, "");
    app_.add_option(flag, named_.back().second, description + " (config key " + key + ")");
  }
  CLI::Option* addOverrides() { return cli::addOverrides(app_, overrides_); }

  // The file, then the named options, then the --set overrides in the order given; a bad
  // key or value is a usage error.
  ExperimentConfig load() const {
    try {
      ExperimentConfig config = loadExperimentConfig(path_);
      for (const auto& [key, value] : named_)
        if (!value.empty()) applyOverride(config, key + "=" + value);
      for (const auto& o : overrides_) applyOverride(config, o);
      return config;
    } catch (const ConfigError& e) {
      throw UsageError(e.what());
    }
  }

 private:
  CLI::App& app_;
  std::string path_;
  std::list<std::pair<std::string, std::string>> named_;  // CLI11 holds their addresses
  std::vector<std::string> overrides_;
};

// --workers, --rank, --store, --store-timeout: this process' place in a data-parallel run.
class DistributedCliOptions {
 public:
  explicit DistributedCliOptions(CLI::App& app) {
    app.add_option("--workers", options_.workers,
                   "data-parallel worker processes (default 1); without --rank this process "
                   "starts the others on this host itself");
    app.add_option("--rank", rank_,
                   "this worker, 0 .. workers-1, when each worker is started by hand (on "
                   "several hosts: the same command but --rank on each)");
    app.add_option("--store", options_.store,
                   "rendezvous: HOST:PORT served by worker 0 (default " + options_.store +
                       ") or file:PATH on a shared file system");
    app.add_option("--store-timeout", options_.timeout_s,
                   "seconds to wait for the other workers, at the start and in every step");
  }
  // Throws UsageError for a bad world size, rank or store.
  DistributedOptions get() const {
    DistributedOptions o = options_;
    o.rank = rank_ < 0 ? 0 : rank_;
    try {
      o.validate();
    } catch (const ConfigError& e) {
      throw UsageError(e.what());
    }
    return o;
  }
  // True when this process is to start the other workers (--workers > 1 without --rank).
  bool startsTheOthers() const { return options_.workers > 1 && rank_ < 0; }

 private:
  DistributedOptions options_;
  int rank_ = -1;
};

// What a tool's messages start with: "[train] ", or "[train 1] " in a data-parallel run.
inline std::string logPrefix(const std::string& tool, const DistributedOptions& o) {
  return o.enabled() ? "[" + tool + " " + std::to_string(o.rank) + "] " : "[" + tool + "] ";
}

// Set by SIGINT / SIGTERM once stopOnSignals() ran.
inline std::atomic<bool> g_stop{false};
inline void stopOnSignals() {
  std::signal(SIGINT, [](int) { g_stop = true; });
  std::signal(SIGTERM, [](int) { g_stop = true; });
}

}  // namespace cli
}  // namespace ssosil_learning
