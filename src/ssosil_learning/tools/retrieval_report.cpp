// retrieval_report: TR@k of trained encoders on a dataset (retrieval_report --help).
#include <iostream>
#include <string>
#include <vector>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/eval/retrieval_report.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"
#include "tool_cli.h"

namespace {

// "[[FRACTION:]METHOD=]CHECKPOINT", e.g. "15%:+Contrastive=runs/pm15/teacher".
ssosil_learning::ReportEntry parseEntry(const std::string& text) {
  ssosil_learning::ReportEntry e;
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
  if (e.checkpoint.empty())
    throw ssosil_learning::cli::UsageError("--entry " + text + ": no checkpoint");
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  CLI::App app(
      "TR@k of trained encoders on a dataset, as report.md + report.csv + a t-SNE picture.\n"
      "An entry's method defaults to its config's (Imitation, +Contrastive, ..., +Relabel) and\n"
      "its labelled fraction to its labels file's. True tasks come from the bags' episode info\n"
      "(evaluation only). E.g. --entry '15%:+Contrastive=runs/pm15/teacher' --entry\n"
      "runs/pm15/student_1.",
      "retrieval_report");
  std::string dataset_dir;
  RetrievalReportOptions options;
  std::vector<ReportEntry> entries;  // in the order given
  bool no_tsne = false;
  app.add_option("--dataset", dataset_dir, "demo bags directory")->required();
  app.add_option("--out", options.out_dir, "report directory")->required();
  app.add_option_function<std::string>(
         "--entry", [&](const std::string& v) { entries.push_back(parseEntry(v)); },
         "[[FRACTION:]METHOD=]CHECKPOINT, repeatable")
      ->trigger_on_parse()
      ->allow_extra_args(false);
  app.add_option_function<std::string>(
         "--pipeline",
         [&](const std::string& v) {
           for (const auto& e : pipelineReportEntries(v)) entries.push_back(e);
         },
         "a pipeline directory: its teacher/ and every student_<r>/, repeatable")
      ->trigger_on_parse()
      ->allow_extra_args(false);
  app.add_option("--ks", options.ks, "k of TR@k, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--subset", options.subset,
                 "demos scored: all, training, labelled, unlabelled or evaluation")
      ->capture_default_str();
  app.add_option("--labels", options.labels_file, "labels file (for --subset)");
  app.add_option("--threads", options.threads, "torch threads")->capture_default_str();
  app.add_option("--tsne-max-points", options.tsne_max_points, "t-SNE points per encoder")
      ->capture_default_str();
  app.add_flag("--no-tsne", no_tsne, "no t-SNE picture");
  return cli::runTool(
      app, argc, argv,
      [&] {
        if (entries.empty()) throw cli::UsageError("give at least one --entry or --pipeline");
        if (no_tsne) options.tsne_script = "none";
        options.git_commit = sourceGitCommit();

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
        if (!report.tsne_error.empty())
          std::cerr << "retrieval_report: " << report.tsne_error << "\n";
        return 0;
      },
      2);
}
