// train: teacher/student training without ROS (train --help).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "config_options.h"
#include "local_workers.h"
#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  CLI::App app(
      "Teacher/student training without ROS. Ctrl-C stops after the current step and writes a\n"
      "checkpoint; rerunning the same command resumes from it. With --workers N the steps\n"
      "are shared by N data-parallel processes (libtorch c10d, Gloo) that reach the same\n"
      "parameters as one process.",
      "train");
  cli::ConfigOptions config_options(app);
  config_options.addNamed("--dataset", "dataset_dir", "demo bags directory");
  config_options.addNamed("--labels", "labels_file", "labels file");
  config_options.addNamed("--run-dir", "run_dir", "run directory");
  config_options.addNamed("--steps", "steps", "training steps");
  config_options.addNamed("--seed", "seed", "training seed");
  config_options.addOverrides();
  cli::DistributedCliOptions distributed(app);
  return cli::runTool(
      app, argc, argv,
      [&] {
        const ExperimentConfig config = config_options.load();
        if (config.run_dir.empty())
          throw cli::UsageError("config key 'run_dir' is unset (--run-dir)");
        TrainerHooks hooks;
        hooks.distributed = distributed.get();
        const bool lead = hooks.distributed.rank == 0;
        const std::string who = cli::logPrefix("train", hooks.distributed);
        hooks.log = [who](const std::string& msg) { std::cerr << who << msg << std::endl; };
        hooks.git_commit = sourceGitCommit();

        cli::stopOnSignals();
        const auto others = cli::startLocalWorkers(distributed.startsTheOthers(), argc, argv,
                                                   hooks.distributed.workers);
        Trainer trainer(config, hooks);
        std::cerr << who << config.phase << ": run dir " << config.run_dir << ", step "
                  << trainer.currentStep() << "/" << config.steps << ", commit " << hooks.git_commit
                  << std::endl;

        ProgressThrottle throttle(config.log_every_seconds);
        const std::int64_t first_step = trainer.currentStep();
        double step_seconds = 0.0, communication_seconds = 0.0;
        trainer.run([&](const StepMetrics& m) {
          step_seconds += m.step_seconds;
          communication_seconds += m.communication_seconds;
          if (lead && throttle.due(m)) std::cout << formatMetrics(m) << std::endl;
          return !cli::g_stop.load();
        });
        if (others) others->wait();
        const std::int64_t steps = trainer.currentStep() - first_step;
        std::cerr << who << "done at step " << trainer.currentStep() << "; latest checkpoint in "
                  << config.run_dir << "/latest; " << steps << " steps in " << step_seconds
                  << " s (" << (step_seconds > 0 ? steps / step_seconds : 0.0) << " it/s), "
                  << communication_seconds << " s of it in collectives" << std::endl;
        return 0;
      },
      2);
}
