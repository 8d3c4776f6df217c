#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ssosil_learning/distributed/workers.h"
#include "ssosil_learning/relabel/relabel_settings.h"

namespace ssosil_learning {

class DemoDataset;
struct LabelSet;

// One relabelling (the method's second step): embed the training demos with a teacher's encoder,
// find every unlabelled demo's k nearest neighbours (L2, itself excluded) and make them
// pseudo-pairs (unlabelled demo, neighbour). Torch-free to callers.
//
// Neighbour pool. By default (`neighbours = "unlabelled"`) an unlabelled demo's neighbours are
// drawn from the unlabelled demos only, as the paper relabels the unlabelled set: the
// labelled demos already have exact pairs, and a labelled neighbour would let the student's
// pseudo-pair batches re-weight the labelled set. `"training"` draws them from unlabelled ∪
// labelled demos (queries are still the unlabelled demos only).
//
// The request names the teacher (the encoder trained just before the round: a pipeline
// relabels round 1 with its teacher, round r with student r-1) and the round's directory:
//   <out_dir>/embeddings.csv   row,episode,file,split,label,true_task,z_0..
//   <out_dir>/pseudo_pairs.csv query_file,neighbour_file,query_episode,neighbour_episode,rank,
//                              distance,same_task
//   <out_dir>/relabel.yaml     request, teacher, dataset, counts, TR, time
//   <out_dir>/pseudo_labels.yaml  with label_clusters: the labels file the student trains on
// written into a staging directory and swapped in only when complete, so a killed or failed
// relabel leaves the previous round's files as they were. `true_task` / `same_task` are
// evaluation-only columns (-1 / empty when unknown): nothing that trains reads them.
//
// The settings (relabel_settings.h), then what the caller fixes: the round, the teacher, the
// directory. With label_clusters, one process only (no worker group); the round's
// pseudo_labels.yaml is the labels file its student trains on.
struct RelabelRequest : RelabelSettings {
  int round = 1;                   // >= 1; recorded, and names the round in messages
  unsigned seed = 0;               // the k-means of label_clusters
  int threads = 2;                 // torch and FAISS threads
  std::string out_dir;             // required: the round's directory
  std::string teacher_checkpoint;  // required: a checkpoint or run directory (its latest)
  // TR@k reported for the unlabelled demos (each capped at pool size - 1).
  std::vector<int> report_ks = {1, 10, 50, 100, 200};

  void validate() const;  // throws ConfigError "relabel: <field> ..."
};

struct RelabelResult {
  int round = 0;
  int k = 0;
  std::size_t num_demos = 0;  // embedded training demos (labelled + unlabelled)
  std::size_t num_labelled = 0;
  std::size_t num_unlabelled = 0;  // the queries
  std::size_t num_pairs = 0;
  std::size_t num_covered = 0;  // unlabelled demos with at least one pair
  // label_clusters: the unlabelled demos given a pseudo-label, and the labels file holding
  // them ("" without); evaluation only: the share whose pseudo-label is their true task.
  std::size_t num_pseudo_labelled = 0;
  std::string labels_file;
  double pseudo_label_accuracy = -1.0;
  // Share of the pseudo-pairs whose two demos have the same true task, i.e. TR@k of the
  // unlabelled demos searched in the neighbour pool; -1 when no ground truth is available.
  double tr_score = -1.0;
  // "propagation" / "kmeans", evaluation only: the share of the unlabelled demos with a pair
  // whose pseudo-task is their true task; -1 otherwise.
  double pseudo_task_accuracy = -1.0;
  // (k, TR@k) of the unlabelled demos, neighbours from the same pool, for each report k
  // (capped at pool size - 1); empty without ground truth.
  std::vector<std::pair<int, double>> tr_scores;
  std::string dir;                 // the request's out_dir, absolute
  std::vector<std::string> files;  // absolute paths of the files written
  std::string pairs_file;          // the one of them that holds the pseudo-pairs
  std::string teacher_checkpoint;  // the checkpoint directory used
  std::int64_t teacher_step = 0;
  std::string dataset_fingerprint;
  std::string git_commit = "unknown";
  double embed_seconds = 0.0;
  double knn_seconds = 0.0;
  double seconds = 0.0;  // the whole relabel, files included
  // (unlabelled demo, neighbour) as dataset episode indices: what Trainer::setPseudoPairs
  // takes.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
};

struct RelabelHooks {
  std::function<void(const std::string&)> log;  // may be empty
  std::string git_commit = "unknown";           // recorded in relabel.yaml
  // Evaluation only: the true task of every dataset episode, for the TR scores (callers that
  // link the eval layer give readTrueTasks). Empty, or when it throws: the scores are -1.
  // Called after the pseudo-pairs are made.
  std::function<std::vector<int>(const DemoDataset&)> true_tasks;
  // Test seam: called with the staging directory once every file is in it, before it replaces
  // out_dir. Throwing here is what a kill or a full disk looks like.
  std::function<void(const std::string& staging_dir)> before_commit;
  // Data-parallel workers sharing the relabel: each embeds its share of the demos and
  // searches its share of the queries (the index is built once, by worker 0); the pairs are
  // those of one process. Worker 0 then scores and writes the files; the others return the
  // pairs and write nothing.
  std::shared_ptr<WorkerGroup> group;
};

// Runs one relabel. Throws, with nothing written or overwritten:
//   ConfigError: bad request fields, k <= 0 or k >= pool size, a teacher that does not exist or
//                has no checkpoint;
//   DataError:   no unlabelled demos in `labels`, a labels file naming demos not in the
//                dataset, or a dataset that changed since the teacher was trained (its
//                fingerprint differs from the checkpoint's);
//   LearningError: files that cannot be written.
RelabelResult relabel(const RelabelRequest& request, const DemoDataset& dataset,
                      const LabelSet& labels, const RelabelHooks& hooks = {});

// The pure part of a relabel, on embeddings already computed: no model, no files, no tasks.
// `embeddings` row i is dataset episode episodes[i]; `unlabelled[i]` marks the queries.
// One kNN search serves both the pairs and the TR scores (up to `search_k`, capped at pool
// size - 1): "knn" pairs each query with its first k neighbours, "mutual" keeps those of
// them that pass its test, "propagation" and "kmeans" keep up to k neighbours of the query's
// pseudo-task among its first CANDIDATES_PER_PAIR * k.
// `row_tasks[i]` is row i's task, -1 when unlabelled: needed by "propagation" and "kmeans".
constexpr int CANDIDATES_PER_PAIR = 3;
struct PseudoPairs {
  // (query, neighbour) episode indices, query by query in row order, nearest first.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<int> ranks;        // 1 = nearest; 0 = the demo itself ("self")
  std::vector<float> distances;  // squared L2
  std::vector<std::size_t> query_episodes;
  int search_k = 0;
  // [query_episodes.size() x search_k] neighbour episode indices, nearest first; -1 where an
  // approximate index found fewer.
  std::vector<std::int64_t> search_neighbours;
  std::size_t pool_size = 0;
  std::size_t covered_queries = 0;  // queries with at least one pair
  // "propagation" / "kmeans": every row's pseudo-task and its confidence; empty otherwise.
  std::vector<int> pseudo_tasks;
  std::vector<float> confidence;
  double seconds = 0.0;  // the kNN search and the selection
};
struct KnnSharing;  // knn.h
// `sharing`: the kNN searches split over workers (knn.h).
PseudoPairs makePseudoPairs(const std::vector<float>& embeddings, int dim,
                            const std::vector<std::size_t>& episodes,
                            const std::vector<bool>& unlabelled, const RelabelRequest& request,
                            const std::vector<int>& row_tasks = {},
                            std::shared_ptr<const KnnSharing> sharing = nullptr);

// Evaluation only (true_tasks[episode], -1 = unknown). The share of pairs whose two episodes
// share a known task (-1 for no pairs).
double pseudoPairPrecision(const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                           const std::vector<int>& true_tasks);
// (k, TR@k) of the queries with a known task, neighbours from the pool; each k capped at
// search_k (and the capped value reported). Empty when no query has a known task.
std::vector<std::pair<int, double>> queryRetrievalScores(const PseudoPairs& pseudo_pairs,
                                                         const std::vector<int>& true_tasks,
                                                         const std::vector<int>& ks);

// The summary of a completed relabel directory (its relabel.yaml) and its pseudo-pairs mapped
// onto `dataset` by file name. Throws DataError if the directory is incomplete or names a
// demo the dataset lacks. `pairs` is filled; `tr_scores`, `files` and the counts as recorded.
RelabelResult loadRelabelResult(const std::string& dir, const DemoDataset& dataset);
// True when `dir` holds a complete relabel (relabel.yaml and both CSV files). Also puts back
// a previous result that a kill between the two renames of a non-atomic swap left aside.
bool relabelComplete(const std::string& dir);

}  // namespace ssosil_learning
