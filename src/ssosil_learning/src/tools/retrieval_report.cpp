// retrieval_report: TR@k of trained encoders on a dataset, as report.md + report.csv + t-SNE.
//   retrieval_report --dataset DIR --out DIR [--entry [[FRACTION:]METHOD=]CHECKPOINT ...]
//                    [--pipeline DIR ...] [--ks 1,10,50,100,200] [--subset all|training|
//                    labelled|unlabelled|evaluation] [--labels FILE] [--threads N]
//                    [--tsne-max-points N] [--no-tsne]
// An entry's method defaults to its config's (Imitation, +Contrastive, ..., +Relabel) and its
// labelled fraction to its labels file's; --pipeline adds teacher/ and every student_<r>/.
// True tasks come from the bags' episode info (evaluation only).
#include <iostream>
#include <string>
#include <vector>

#include "cli_args.h"
#include "ssosil_learning/demo_dataset.h"
#include "ssosil_learning/errors.h"
#include "ssosil_learning/ground_truth.h"
#include "ssosil_learning/retrieval_report.h"
#include "ssosil_learning/trainer.h"

namespace {

void usage(std::ostream& os) {
  os << "usage: retrieval_report --dataset DIR --out DIR [--entry [[FRACTION:]METHOD=]CHECKPOINT "
        "...]\n"
        "                        [--pipeline DIR ...] [--ks 1,10,50,100,200] [--subset all]\n"
        "                        [--labels FILE] [--threads N] [--tsne-max-points N] [--no-tsne]\n"
        "  e.g. --entry '15%:+Contrastive=runs/pm15/teacher' --entry runs/pm15/student_1\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  namespace cli = ssosil_learning::cli;
  try {
    std::string dataset_dir;
    RetrievalReportOptions options;
    std::vector<ReportEntry> entries;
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
      if (arg == "--help" || arg == "-h") {
        usage(std::cout);
        return 0;
      } else if (arg == "--dataset") {
        dataset_dir = value();
      } else if (arg == "--out") {
        options.out_dir = value();
      } else if (arg == "--entry") {
        const std::string text = value();
        ReportEntry e;
        const auto sep = text.find('=');
        if (sep == std::string::npos) {
          e.checkpoint = text;
        } else {
          std::string label = text.substr(0, sep);
          e.checkpoint = text.substr(sep + 1);
          const auto colon = label.find(':');
          if (colon != std::string::npos) {
            e.fraction = label.substr(0, colon);
            label = label.substr(colon + 1);
          }
          e.method = label;
        }
        if (e.checkpoint.empty()) throw cli::UsageError("--entry " + text + ": no checkpoint");
        entries.push_back(e);
      } else if (arg == "--pipeline") {
        for (const auto& e : pipelineEntries(value())) entries.push_back(e);
      } else if (arg == "--ks") {
        options.ks = cli::toIntList("ks", value());
      } else if (arg == "--subset") {
        options.subset = value();
      } else if (arg == "--labels") {
        options.labels_file = value();
      } else if (arg == "--threads") {
        options.threads = static_cast<int>(cli::toLong("threads", value()));
      } else if (arg == "--tsne-max-points") {
        options.tsne_max_points = static_cast<int>(cli::toLong("tsne-max-points", value()));
      } else if (arg == "--no-tsne" && !has_inline) {
        options.tsne_script = "none";
      } else {
        throw cli::UsageError("unknown argument " + arg);
      }
    }
    if (dataset_dir.empty()) throw cli::UsageError("--dataset is required");
    if (options.out_dir.empty()) throw cli::UsageError("--out is required");
    if (entries.empty()) throw cli::UsageError("give at least one --entry or --pipeline");
    options.git_commit = currentGitCommit(".");

    const DemoDataset dataset = DemoDataset::load(dataset_dir);
    const std::vector<int> tasks = readTrueTasks(dataset);  // evaluation only
    const RetrievalReport report = writeRetrievalReport(entries, dataset, tasks, options);
    for (const auto& row : report.rows) {
      std::cout << row.entry.fraction << " " << row.entry.method << " (step " << row.scores.step
                << "):";
      for (const auto& [k, s] : row.scores.tr_scores) std::cout << " TR@" << k << " " << s;
      std::cout << "\n";
    }
    std::cout << "report: " << report.markdown_file << ", " << report.csv_file;
    if (!report.tsne_file.empty()) std::cout << ", " << report.tsne_file;
    std::cout << " (" << report.seconds << " s)\n";
    if (!report.tsne_error.empty()) std::cerr << "retrieval_report: " << report.tsne_error << "\n";
    return 0;
  } catch (const cli::UsageError& e) {
    std::cerr << "retrieval_report: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "retrieval_report: " << e.what() << "\n";
    return 1;
  }
}
