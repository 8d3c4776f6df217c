// pipeline: teacher -> relabel -> student rounds without ROS (pipeline --help).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "config_options.h"
#include "local_workers.h"
#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/eval/retrieval_report.h"
#include "ssosil_learning/pipeline/pipeline.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  CLI::App app(
      "Runs teacher/, relabel_round_1/, student_1/, ... under --out. Ctrl-C stops after the\n"
      "current step (the trainer checkpoints); the same command resumes, skipping finished\n"
      "phases. At the end, unless --no-report, <out>/report/ holds the TR table of every\n"
      "trained encoder and a t-SNE picture (ground truth from the bags, evaluation only).\n"
      "With --workers N the training phases are shared by N data-parallel processes; worker 0\n"
      "relabels, evaluates and writes every file.",
      "pipeline");
  cli::ConfigOptions config_options(app);
  config_options.addNamed("--dataset", "dataset_dir", "demo bags directory");
  config_options.addNamed("--labels", "labels_file", "labels file");
  config_options.addNamed("--seed", "seed", "training seed");
  PipelineOptions options;
  bool no_report = false;
  app.add_option("--out", options.dir, "pipeline directory")->required();
  visitPipelineSettings(options, cli::settingFlags(app));
  app.add_option("--student-set", options.student_overrides,
                 "config override for the students only, repeatable, after --set: e.g. "
                 "--set loss.self_supervised_weight=0.5 --student-set "
                 "loss.self_supervised_weight=0.05")
      ->allow_extra_args(false);
  app.add_flag("--no-report", no_report, "no retrieval report at the end");
  config_options.addOverrides()->description(
      "config override for every phase, repeatable: dotted key=value, e.g. --set "
      "optim.lr=3e-4 (applied after the named options, in the order given)");
  cli::DistributedCliOptions distributed(app);
  return cli::runTool(
      app, argc, argv,
      [&] {
        const ExperimentConfig config = config_options.load();
        PipelineHooks hooks;
        hooks.distributed = distributed.get();
        const bool lead = hooks.distributed.rank == 0;
        const bool report = !no_report && lead;
        const std::string who = cli::logPrefix("pipeline", hooks.distributed);
        hooks.log = [who](const std::string& msg) { std::cerr << who << msg << std::endl; };
        hooks.git_commit = sourceGitCommit();
        cli::stopOnSignals();

        const auto others = cli::startLocalWorkers(distributed.startsTheOthers(), argc, argv,
                                                   hooks.distributed.workers);
        Pipeline pipeline(config, options, hooks);
        ProgressThrottle throttle(config.log_every_seconds);
        const PipelineResult result = pipeline.run([&](const PipelineProgress& p) {
          if (lead && p.event == "step" && p.metrics && throttle.due(*p.metrics))
            std::cout << formatMetrics(*p.metrics) << std::endl;
          return !cli::g_stop.load();
        });
        if (others) others->wait();
        if (!lead) return 0;
        std::cerr << who << (result.complete ? "complete" : "stopped") << " after "
                  << result.seconds << " s; summary " << result.summary_file << std::endl;
        if (!result.complete) return 0;
        if (!result.selected.empty())
          std::cerr << who << "selected " << result.selected
                    << (options.stop_on_validation_tr ? " (the highest validation TR@1"
                                                      : " (the last phase")
                    << "; pipeline.yaml: selected, labels_used)" << std::endl;

        if (report) {
          std::vector<int> tasks;
          try {
            tasks = readTrueTasks(pipeline.dataset());  // evaluation only
          } catch (const std::exception& e) {
            std::cerr << "[pipeline] no report: " << e.what() << std::endl;
          }
          if (!tasks.empty()) {
            RetrievalReportOptions ro;
            ro.out_dir = reportDir(options.dir);
            ro.ks = options.report_ks;
            ro.threads = config.threads;
            ro.git_commit = hooks.git_commit;
            const RetrievalReport r = writeRetrievalReport(pipelineReportEntries(options.dir),
                                                           pipeline.dataset(), tasks, ro);
            std::cerr << "[pipeline] report " << r.markdown_file;
            if (!r.tsne_error.empty()) std::cerr << " (" << r.tsne_error << ")";
            std::cerr << std::endl;
          }
        }
        return 0;
      },
      2);
}
