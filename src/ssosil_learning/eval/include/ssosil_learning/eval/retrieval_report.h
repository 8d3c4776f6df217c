#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/relabel/knn.h"

#include "ssosil_learning/relabel/embeddings_file.h"

namespace ssosil_learning {

class DemoDataset;
struct LabelSet;

// Retrieval evaluation of trained encoders (the TR score), torch-free to callers.
// True tasks are evaluation-only input here: they come from readTrueTasks (ground_truth.h).

// One encoder scored on dataset episodes.
struct EncoderScores {
  std::string checkpoint_dir;
  std::int64_t step = 0;
  ExperimentConfig config;  // the checkpoint's
  int dim = 0;
  std::vector<std::size_t> episodes;  // the scored demos (those with a known task)
  std::vector<float> embeddings;      // [episodes.size() x dim]
  // (k, TR@k) for every requested k, each capped at N - 1 (the capped k is reported; a
  // repeated capped k appears once). Empty when fewer than 2 episodes have a task.
  std::vector<std::pair<int, double>> tr_scores;
  std::vector<TaskRetrieval> by_task;  // TR@1 per true task (empty with tr_scores)
  double seconds = 0.0;
};

// Embeds `episodes` (all if empty; those with task -1 are dropped) with a checkpoint (or a run
// dir's latest) and scores TR@k. Exact kNN (FAISS). Throws CheckpointError, DataError.
EncoderScores evaluateEncoder(const std::string& checkpoint, const DemoDataset& dataset,
                              const std::vector<int>& true_tasks, const std::vector<int>& ks,
                              const std::vector<std::size_t>& episodes = {}, int threads = 2);

// The protocol's method name of a run's config: "Imitation", "+Contrastive", "+Contrastive+Aug",
// with "+Relabel" for a student phase ("+Relabel x2" for round 2, ...).
std::string describeMethod(const ExperimentConfig& config);

// One row of the report.
struct ReportEntry {
  std::string checkpoint;  // checkpoint or run dir
  std::string method;      // empty: describeMethod of its config
  std::string fraction;    // labelled fraction as shown ("15%"); empty: from its labels file
};

struct RetrievalReportOptions {
  std::string out_dir;  // required: report.md, report.csv, embeddings/, tsne.png
  std::vector<int> ks = {1, 10, 50, 100, 200};
  // Scored demos: "all" (every dataset demo), "training" (labelled + unlabelled),
  // "unlabelled", "evaluation" (validation + held_out), from `labels_file` or else each
  // entry's own labels file.
  std::string subset = "all";
  std::string labels_file;
  int threads = 2;
  std::string tsne_script;     // empty: find scripts/plot_tsne.py; "none": no picture
  int tsne_max_points = 1500;  // per encoder (t-SNE is O(N^2)); a seeded sample
  std::string git_commit = "unknown";

  void validate() const;  // throws ConfigError
};

struct RetrievalReportRow {
  ReportEntry entry;  // method and fraction resolved
  EncoderScores scores;
  unsigned seed = 0;
  std::string labels_file;
  std::string embeddings_file;
};

struct RetrievalReport {
  std::vector<RetrievalReportRow> rows;  // in entry order
  std::string markdown_file;
  std::string csv_file;
  std::string tsne_file;  // empty when not drawn
  std::string tsne_error;
  double seconds = 0.0;
};

// Scores every entry, then writes report.md (rows: labelled fraction x method, mean ± std
// where several entries (seeds) share one; a per-entry table; TR@1 per true task with the
// task each encoder most often confuses it with; provenance; the t-SNE picture),
// report.csv (one line per entry) and embeddings/<n>_<name>.csv. A failed t-SNE plot is
// reported in tsne_error, not thrown.
RetrievalReport writeRetrievalReport(const std::vector<ReportEntry>& entries,
                                     const DemoDataset& dataset, const std::vector<int>& true_tasks,
                                     const RetrievalReportOptions& options);

}  // namespace ssosil_learning
