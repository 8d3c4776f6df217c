// train: teacher/student training without ROS.
//   train --config config/pointmass.yaml --dataset DIR --labels FILE --run-dir DIR
//         [--steps N] [--seed S] [--set key=value ...]
// Ctrl-C stops after the current step and writes a checkpoint; rerunning the same command
// resumes from it.
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "ssosil_learning/errors.h"
#include "ssosil_learning/trainer.h"
#include "ssosil_learning/trainer_config.h"

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) { g_stop = true; }

void usage(std::ostream& os) {
  os << "usage: train --config FILE [--dataset DIR] [--labels FILE] [--run-dir DIR]\n"
        "             [--steps N] [--seed S] [--set key=value ...]\n"
        "  --set takes dotted config keys, e.g. --set optim.lr=3e-4 --set "
        "loss.contrastive_weight=0\n"
        "  Ctrl-C stops after the current step and checkpoints; the same command resumes.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  std::string config_path;
  std::vector<std::string> overrides;
  try {
    for (int i = 1; i < argc; ++i) {
      std::string arg = argv[i];
      // "--name VALUE" or "--name=VALUE".
      std::string inline_value;
      bool has_inline = false;
      const auto eq = arg.find('=');
      if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
        inline_value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        has_inline = true;
      }
      auto value = [&]() -> std::string {
        if (has_inline) return inline_value;
        if (i + 1 >= argc) throw ConfigError("missing value after " + arg);
        return argv[++i];
      };
      if (arg == "--help" || arg == "-h") {
        usage(std::cout);
        return 0;
      } else if (arg == "--config") {
        config_path = value();
      } else if (arg == "--dataset") {
        overrides.push_back("dataset_dir=" + value());
      } else if (arg == "--labels") {
        overrides.push_back("labels_file=" + value());
      } else if (arg == "--run-dir") {
        overrides.push_back("run_dir=" + value());
      } else if (arg == "--steps") {
        overrides.push_back("steps=" + value());
      } else if (arg == "--seed") {
        overrides.push_back("seed=" + value());
      } else if (arg == "--set") {
        overrides.push_back(value());
      } else {
        throw ConfigError("unknown argument " + arg);
      }
    }
    if (config_path.empty()) throw ConfigError("--config is required");

    // File first, then the flags in the order given: the later wins.
    TrainerConfig config = loadTrainerConfig(config_path);
    for (const auto& o : overrides) applyOverride(config, o);
    if (config.run_dir.empty()) throw ConfigError("config key 'run_dir' is unset (--run-dir)");

    TrainerHooks hooks;
    hooks.log = [](const std::string& msg) { std::cerr << "[train] " << msg << std::endl; };
    hooks.git_commit = currentGitCommit(".");

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    Trainer trainer(config, hooks);
    std::cerr << "[train] " << config.phase << ": run dir " << config.run_dir << ", step "
              << trainer.currentStep() << "/" << config.steps << ", commit " << hooks.git_commit
              << std::endl;

    auto last_print = std::chrono::steady_clock::now();
    trainer.run([&](const StepMetrics& m) {
      const auto now = std::chrono::steady_clock::now();
      const bool due =
          std::chrono::duration<double>(now - last_print).count() >= config.log_every_seconds;
      if (due || m.step == m.total_steps || m.step == 1 || !m.checkpoint.empty() || m.skipped) {
        std::cout << formatMetrics(m);
        if (!m.checkpoint.empty()) std::cout << " | saved " << m.checkpoint;
        std::cout << std::endl;
        last_print = now;
      }
      return !g_stop.load();
    });
    std::cerr << "[train] done at step " << trainer.currentStep() << "; latest checkpoint in "
              << config.run_dir << "/latest" << std::endl;
    return 0;
  } catch (const ConfigError& e) {
    std::cerr << "train: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "train: " << e.what() << "\n";
    return 1;
  }
}
