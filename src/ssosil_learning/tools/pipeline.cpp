// pipeline: teacher -> relabel -> student rounds without ROS (pipeline --help).
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "config_options.h"
#include "local_workers.h"
#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/ground_truth.h"
#include "ssosil_learning/pipeline/pipeline.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/relabel/retrieval_report.h"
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
  app.add_option("--rounds", options.rounds, "students trained in turn; 0: the teacher only")
      ->capture_default_str();
  app.add_option("--k", options.k, "neighbours per unlabelled demo")->capture_default_str();
  app.add_option("--teacher-steps", options.teacher_steps, "0: the config's steps")
      ->capture_default_str();
  app.add_option("--student-steps", options.student_steps, "0: the config's steps")
      ->capture_default_str();
  app.add_option("--index", options.index, "kNN index: flat, ivf or hnsw")->capture_default_str();
  app.add_option("--ivf-probe", options.ivf_probe, "ivf: lists visited per query")
      ->capture_default_str();
  app.add_option("--neighbours", options.neighbours, "neighbour pool: unlabelled or training")
      ->capture_default_str();
  app.add_option("--selection", options.selection,
                 "which neighbours become pairs: knn, mutual, propagation, kmeans or self")
      ->capture_default_str();
  app.add_option("--min-confidence", options.min_confidence,
                 "propagation / kmeans: pseudo-task confidence cut")
      ->capture_default_str();
  app.add_option("--label-clusters", options.label_clusters,
                 "from round 2: pseudo-label the unlabelled demos by this many clusters of the "
                 "previous student's embedding (0: off)")
      ->capture_default_str();
  app.add_flag("--stop-on-validation-tr", options.stop_on_validation_tr,
               "end the rounds (at most --rounds) once a student's TR@1 on the labels file's "
               "validation demos is no better than its teacher's");
  app.add_flag("--warm-start", options.warm_start,
               "each student starts from the weights of the encoder that relabelled its round "
               "(default: from scratch)");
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
        auto last_print = std::chrono::steady_clock::now();
        const PipelineResult result = pipeline.run([&](const PipelineProgress& p) {
          if (lead && p.event == "step" && p.metrics) {
            const StepMetrics& m = *p.metrics;
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - last_print).count() >=
                    config.log_every_seconds ||
                m.step == m.total_steps || m.step == 1 || !m.checkpoint.empty()) {
              std::cout << formatMetrics(m);
              if (!m.checkpoint.empty()) std::cout << " | saved " << m.checkpoint;
              std::cout << std::endl;
              last_print = now;
            }
          }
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
