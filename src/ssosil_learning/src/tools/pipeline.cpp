// pipeline: teacher -> relabel -> student rounds without ROS (teacher, relabel, student, iterate).
//   pipeline --config config/pointmass.yaml --dataset DIR --labels FILE --out DIR
//            [--rounds N] [--k K] [--teacher-steps N] [--student-steps N] [--seed S]
//            [--index flat|ivf|hnsw] [--ivf-probe N] [--neighbours unlabelled|training]
//            [--selection knn|mutual|propagation|kmeans|self] [--min-confidence C]
//            [--stop-on-validation-tr] [--set key=value ...] [--no-report]
// Ctrl-C stops after the current step (the trainer checkpoints); the same command resumes,
// skipping finished phases. At the end, unless --no-report, <out>/report/ holds the TR table
// of every trained encoder and a t-SNE picture (ground truth from the bags, evaluation only).
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "cli_args.h"
#include "ssosil_learning/errors.h"
#include "ssosil_learning/ground_truth.h"
#include "ssosil_learning/pipeline.h"
#include "ssosil_learning/retrieval_report.h"
#include "ssosil_learning/trainer.h"
#include "ssosil_learning/trainer_config.h"

namespace {

std::atomic<bool> g_stop{false};

void onSignal(int) { g_stop = true; }

void usage(std::ostream& os) {
  os << "usage: pipeline --config FILE --dataset DIR --labels FILE --out DIR [--rounds N] [--k K]\n"
        "                [--teacher-steps N] [--student-steps N] [--seed S] [--index "
        "flat|ivf|hnsw]\n"
        "                [--ivf-probe N] [--neighbours unlabelled|training]\n"
        "                [--selection knn|mutual|propagation|kmeans|self] [--min-confidence C]\n"
        "                [--stop-on-validation-tr] [--set key=value ...] [--no-report]\n"
        "  Runs teacher/, relabel_round_1/, student_1/, ... under --out (default rounds 1, k 10).\n"
        "  --stop-on-validation-tr ends the rounds (at most --rounds) once a student's TR@1 on\n"
        "  the labels file's validation demos is no better than its teacher's.\n"
        "  --set takes dotted config keys, e.g. --set optim.lr=3e-4 (applies to every phase).\n"
        "  Ctrl-C stops after the current step; the same command resumes.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  namespace cli = ssosil_learning::cli;
  try {
    std::string config_path;
    std::vector<std::string> overrides;
    PipelineOptions options;
    bool report = true;
    for (int i = 1; i < argc; ++i) {
      std::string arg = argv[i];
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
        if (i + 1 >= argc) throw cli::UsageError("missing value after " + arg);
        return argv[++i];
      };
      auto integer = [&]() { return static_cast<int>(cli::toLong(arg.substr(2), value())); };
      if (arg == "--help" || arg == "-h") {
        usage(std::cout);
        return 0;
      } else if (arg == "--config") {
        config_path = value();
      } else if (arg == "--dataset") {
        overrides.push_back("dataset_dir=" + value());
      } else if (arg == "--labels") {
        overrides.push_back("labels_file=" + value());
      } else if (arg == "--seed") {
        overrides.push_back("seed=" + value());
      } else if (arg == "--set") {
        overrides.push_back(value());
      } else if (arg == "--out") {
        options.dir = value();
      } else if (arg == "--rounds") {
        options.rounds = integer();
      } else if (arg == "--k") {
        options.k = integer();
      } else if (arg == "--teacher-steps") {
        options.teacher_steps = integer();
      } else if (arg == "--student-steps") {
        options.student_steps = integer();
      } else if (arg == "--index") {
        options.index = value();
      } else if (arg == "--ivf-probe") {
        options.ivf_probe = integer();
      } else if (arg == "--neighbours") {
        options.neighbours = value();
      } else if (arg == "--selection") {
        options.selection = value();
      } else if (arg == "--min-confidence") {
        options.min_confidence = cli::toDouble("min-confidence", value());
      } else if (arg == "--stop-on-validation-tr" && !has_inline) {
        options.stop_on_validation_tr = true;
      } else if (arg == "--no-report" && !has_inline) {
        report = false;
      } else {
        throw cli::UsageError("unknown argument " + arg);
      }
    }
    if (config_path.empty()) throw cli::UsageError("--config is required");
    if (options.dir.empty()) throw cli::UsageError("--out is required");

    TrainerConfig config = loadTrainerConfig(config_path);
    for (const auto& o : overrides) applyOverride(config, o);

    PipelineHooks hooks;
    hooks.log = [](const std::string& msg) { std::cerr << "[pipeline] " << msg << std::endl; };
    hooks.git_commit = currentGitCommit(".");
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    Pipeline pipeline(config, options, hooks);
    auto last_print = std::chrono::steady_clock::now();
    const PipelineResult result = pipeline.run([&](const PipelineProgress& p) {
      if (p.event == "step" && p.metrics) {
        const StepMetrics& m = *p.metrics;
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_print).count() >= config.log_every_seconds ||
            m.step == m.total_steps || m.step == 1 || !m.checkpoint.empty()) {
          std::cout << formatMetrics(m);
          if (!m.checkpoint.empty()) std::cout << " | saved " << m.checkpoint;
          std::cout << std::endl;
          last_print = now;
        }
      }
      return !g_stop.load();
    });
    std::cerr << "[pipeline] " << (result.complete ? "complete" : "stopped") << " after "
              << result.seconds << " s; summary " << result.summary_file << std::endl;
    if (!result.complete) return 0;

    if (report) {
      std::vector<int> tasks;
      try {
        tasks = readTrueTasks(pipeline.dataset());  // evaluation only
      } catch (const std::exception& e) {
        std::cerr << "[pipeline] no report: " << e.what() << std::endl;
      }
      if (!tasks.empty()) {
        RetrievalReportOptions ro;
        ro.out_dir = options.dir + "/report";
        ro.ks = options.report_ks;
        ro.threads = config.threads;
        ro.git_commit = hooks.git_commit;
        const RetrievalReport r =
            writeRetrievalReport(pipelineEntries(options.dir), pipeline.dataset(), tasks, ro);
        std::cerr << "[pipeline] report " << r.markdown_file;
        if (!r.tsne_error.empty()) std::cerr << " (" << r.tsne_error << ")";
        std::cerr << std::endl;
      }
    }
    return 0;
  } catch (const cli::UsageError& e) {
    std::cerr << "pipeline: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  } catch (const ConfigError& e) {
    std::cerr << "pipeline: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pipeline: " << e.what() << "\n";
    return 1;
  }
}
