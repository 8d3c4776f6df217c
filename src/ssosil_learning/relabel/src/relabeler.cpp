#include "ssosil_learning/relabel/relabeler.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "relabel_files.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/distributed/worker_group.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/relabel/demo_clusters.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/relabel/embeddings_file.h"
#include "ssosil_learning/relabel/encoder_view.h"
#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/relabel/pseudo_labels.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// The round's files (relabel_files.h).
using detail::EMBEDDINGS_FILE;
using detail::PAIRS_FILE;
using detail::PSEUDO_LABELS_FILE;
using detail::roundFiles;
using detail::SUMMARY_FILE;
using detail::summaryYaml;
using detail::writePairs;

// Ground truth for the scores: evaluation only, read after the pairs exist, and only from the
// caller (the relabel layer does not link the ground-truth readers).
std::vector<int> evaluationTasks(const DemoDataset& dataset, const RelabelHooks& hooks) {
  const auto note = [&](const std::string& m) {
    if (hooks.log) hooks.log(m);
  };
  try {
    std::vector<int> tasks;
    if (!hooks.true_tasks) {
      note("relabel: no ground truth given: TR scores are -1");
      return {};
    }
    tasks = hooks.true_tasks(dataset);
    if (tasks.size() != dataset.numEpisodes()) {
      note("relabel: ground truth has " + std::to_string(tasks.size()) + " tasks for " +
           std::to_string(dataset.numEpisodes()) + " demos: TR scores are -1");
      return {};
    }
    return tasks;
  } catch (const std::exception& e) {
    note(std::string("relabel: no ground truth (") + e.what() + "): TR scores are -1");
    return {};
  }
}

// The embeddings of `rows`, each worker embedding its share and the rows gathered.
std::vector<float> embedShared(WorkerGroup& group, const Embedder& embedder,
                               const DemoDataset& dataset, const std::vector<std::size_t>& rows) {
  const auto n = static_cast<std::int64_t>(rows.size());
  std::vector<std::int64_t> counts;
  for (int w = 0; w < group.size(); ++w) {
    const auto [b, e] = shardOf(n, w, group.size());
    counts.push_back(e - b);
  }
  const auto [b, e] = shardOf(n, group.rank(), group.size());
  std::vector<float> local;
  if (e > b)
    local = detail::embedEpisodesOf(embedder, dataset,
                                    std::vector<std::size_t>(rows.begin() + b, rows.begin() + e));
  const torch::Tensor mine =
      torch::from_blob(local.data(), {e - b, embedder.dim()}, torch::kFloat).clone();
  const torch::Tensor all = group.allGatherRows(mine, counts, "gathering the embeddings");
  return std::vector<float>(all.data_ptr<float>(), all.data_ptr<float>() + all.numel());
}

// kNN searches split over the group (knn.h).
std::shared_ptr<const KnnSharing> knnSharing(const std::shared_ptr<WorkerGroup>& group) {
  auto s = std::make_shared<KnnSharing>();
  s->rank = group->rank();
  s->workers = group->size();
  s->share = [group](const std::string& bytes) {
    return group->broadcastBytes(bytes, "sharing the kNN index");
  };
  s->gather = [group](std::vector<std::int64_t>& ids, std::vector<float>& distances, int k,
                      const std::vector<std::size_t>& rows) {
    std::vector<std::int64_t> counts(rows.begin(), rows.end());
    const auto mine = static_cast<std::int64_t>(ids.size() / std::max(1, k));
    const torch::Tensor i =
        group->allGatherRows(torch::from_blob(ids.data(), {mine, k}, torch::kLong).clone(), counts,
                             "gathering neighbours");
    const torch::Tensor d =
        group->allGatherRows(torch::from_blob(distances.data(), {mine, k}, torch::kFloat).clone(),
                             counts, "gathering distances");
    ids.assign(i.data_ptr<std::int64_t>(), i.data_ptr<std::int64_t>() + i.numel());
    distances.assign(d.data_ptr<float>(), d.data_ptr<float>() + d.numel());
  };
  return s;
}

}  // namespace

void RelabelRequest::validate() const {
  try {
    RelabelSettings::validate();
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("relabel: ") + e.what());
  }
  if (round < 1) throw ConfigError("relabel: round must be >= 1, got " + std::to_string(round));
  if (threads <= 0) throw ConfigError("relabel: threads must be > 0");
  if (out_dir.empty()) throw ConfigError("relabel: out_dir is unset");
  if (teacher_checkpoint.empty()) throw ConfigError("relabel: teacher_checkpoint is unset");
  for (int rk : report_ks)
    if (rk < 1) throw ConfigError("relabel: report_ks must be >= 1, got " + std::to_string(rk));
}

namespace {

// The round's training demos, checked against the dataset before anything is loaded.
struct RoundDemos {
  std::map<std::size_t, int> labelled_task;  // episode -> task
  std::size_t num_unlabelled = 0;
  std::vector<std::size_t> rows;  // every training demo, in episode order
  std::vector<bool> is_unlabelled;
};

RoundDemos roundDemos(const RelabelRequest& request, const DemoDataset& dataset,
                      const LabelSet& labels, const std::string& round_name) {
  RoundDemos d;
  std::set<std::size_t> unlabelled_set;
  for (const LabelledDemo& l : labels.labelled) {
    const long e = dataset.findEpisode(l.file);
    if (e < 0)
      throw DataError(round_name + ": labelled demo " + l.file + " is not in the dataset " +
                      dataset.dir());
    d.labelled_task[static_cast<std::size_t>(e)] = l.task_id;
  }
  for (const std::string& f : labels.unlabelled) {
    const long e = dataset.findEpisode(f);
    if (e < 0)
      throw DataError(round_name + ": unlabelled demo " + f + " is not in the dataset " +
                      dataset.dir());
    if (d.labelled_task.count(static_cast<std::size_t>(e)))
      throw DataError(round_name + ": " + f + " is both labelled and unlabelled");
    unlabelled_set.insert(static_cast<std::size_t>(e));
  }
  if (unlabelled_set.empty())
    throw DataError(round_name + ": the labels have no unlabelled demos (" +
                    std::to_string(labels.labelled.size()) +
                    " labelled): there is nothing to relabel");
  for (const auto& [e, task] : d.labelled_task) d.rows.push_back(e);
  d.rows.insert(d.rows.end(), unlabelled_set.begin(), unlabelled_set.end());
  std::sort(d.rows.begin(), d.rows.end());
  d.is_unlabelled.resize(d.rows.size());
  for (std::size_t i = 0; i < d.rows.size(); ++i)
    d.is_unlabelled[i] = unlabelled_set.count(d.rows[i]);
  d.num_unlabelled = unlabelled_set.size();
  const std::size_t pool = request.neighbours == "unlabelled" ? d.num_unlabelled : d.rows.size();
  if (static_cast<std::size_t>(request.k) >= pool)
    throw ConfigError(round_name + ": k = " + std::to_string(request.k) + " must be below the " +
                      std::to_string(pool) + " demos of the neighbour pool ('" +
                      request.neighbours + "'; each demo is excluded from its own neighbours)");
  return d;
}

// The round's teacher, refused when it was trained on another dataset or env.
std::unique_ptr<Embedder> roundTeacher(const RelabelRequest& request, const DemoDataset& dataset,
                                       const std::string& round_name) {
  const std::string& teacher_dir = request.teacher_checkpoint;
  if (!fs::exists(teacher_dir))
    throw ConfigError(round_name + ": no teacher for this round: " + teacher_dir +
                      " does not exist");
  std::unique_ptr<Embedder> embedder;
  try {
    embedder = std::make_unique<Embedder>(teacher_dir, request.threads);
  } catch (const CheckpointError& e) {
    throw ConfigError(round_name + ": no usable teacher checkpoint in " + teacher_dir + ": " +
                      e.what());
  }
  const std::string fingerprint = readCheckpointMeta(embedder->checkpointDir()).dataset_fingerprint;
  if (!fingerprint.empty() && fingerprint != dataset.fingerprint())
    throw DataError(round_name + ": the dataset changed since the teacher was trained: " +
                    embedder->checkpointDir() + " was trained on dataset " + fingerprint + ", " +
                    (dataset.dir().empty() ? std::string("this one") : dataset.dir()) + " is now " +
                    dataset.fingerprint() + " (retrain the teacher on it)");
  if (embedder->config().env != dataset.env())
    throw DataError(round_name + ": the teacher was trained on env '" + embedder->config().env +
                    "', the dataset is '" + dataset.env() + "'");
  return embedder;
}

// Evaluation only, after the pairs are fixed: pair precision, retrieval per k and the
// pseudo-tasks' accuracy over the covered unlabelled demos.
void scoreAgainstTruth(RelabelResult& r, const PseudoPairs& pp, const RoundDemos& d,
                       const std::vector<int>& true_tasks, const std::vector<int>& report_ks) {
  if (true_tasks.empty()) return;
  r.tr_score = pseudoPairPrecision(pp.pairs, true_tasks);
  r.tr_scores = queryRetrievalScores(pp, true_tasks, report_ks);
  if (pp.pseudo_tasks.empty()) return;
  std::set<std::size_t> covered;
  for (const auto& pair : pp.pairs) covered.insert(pair.first);
  std::size_t right = 0;
  for (std::size_t i = 0; i < d.rows.size(); ++i)
    if (d.is_unlabelled[i] && covered.count(d.rows[i]))
      right += pp.pseudo_tasks[i] == true_tasks[d.rows[i]] ? 1 : 0;
  if (!covered.empty()) r.pseudo_task_accuracy = static_cast<double>(right) / covered.size();
}

}  // namespace

RelabelResult relabel(const RelabelRequest& request, const DemoDataset& dataset,
                      const LabelSet& labels, const RelabelHooks& hooks) {
  const auto t0 = Clock::now();
  const auto log = [&](const std::string& m) {
    if (hooks.log) hooks.log(m);
  };
  request.validate();
  const std::string round_name = "relabel round " + std::to_string(request.round);

  // Cheap checks first: nothing is loaded or written before the request is known to be good.
  const RoundDemos d = roundDemos(request, dataset, labels, round_name);
  const std::vector<std::size_t>& rows = d.rows;
  if (request.label_clusters > 0 && hooks.group)
    throw ConfigError(round_name + ": label_clusters runs in one process, not in a worker group");
  const std::unique_ptr<Embedder> embedder = roundTeacher(request, dataset, round_name);

  RelabelResult r;
  r.round = request.round;
  r.k = request.k;
  r.num_demos = rows.size();
  r.num_labelled = d.labelled_task.size();
  r.num_unlabelled = d.num_unlabelled;
  r.dir = absolutePath(request.out_dir);
  r.teacher_checkpoint = absolutePath(embedder->checkpointDir());
  r.teacher_step = embedder->step();
  r.dataset_fingerprint = dataset.fingerprint();
  r.git_commit = hooks.git_commit;

  // Step 2 of the method: embed with the teacher, k nearest neighbours, pseudo-pairs.
  const auto t_embed = Clock::now();
  const int dim = embedder->dim();
  const std::vector<float> z = hooks.group ? embedShared(*hooks.group, *embedder, dataset, rows)
                                           : detail::embedEpisodesOf(*embedder, dataset, rows);
  r.embed_seconds = secondsSince(t_embed);
  std::vector<int> row_tasks(rows.size(), -1);
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (!d.is_unlabelled[i]) row_tasks[i] = d.labelled_task.at(rows[i]);
  // Pseudo-labels first: the demos they label are no longer queries.
  std::vector<bool> queries = d.is_unlabelled;
  std::vector<int> pseudo_tasks;
  if (request.label_clusters > 0) {
    pseudo_tasks =
        clusterTasks(clusterDemos(z, dim, request.label_clusters, request.seed).cluster, row_tasks);
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (queries[i] && pseudo_tasks[i] >= 0) {
        queries[i] = false;
        ++r.num_pseudo_labelled;
      }
    log(round_name + ": " + std::to_string(r.num_pseudo_labelled) + " of " +
        std::to_string(r.num_unlabelled) + " unlabelled demos pseudo-labelled by " +
        std::to_string(request.label_clusters) + " clusters");
  }
  const std::size_t left = r.num_unlabelled - r.num_pseudo_labelled;
  const std::size_t pool = request.neighbours == "unlabelled" ? left : rows.size();
  if (left > 0 && static_cast<std::size_t>(request.k) >= pool)
    throw ConfigError(round_name + ": the clusters left " + std::to_string(left) +
                      " demos unlabelled, too few to pair with k = " + std::to_string(request.k) +
                      " (fewer label_clusters or a smaller k)");
  PseudoPairs pp;  // none when the clusters labelled every demo
  if (left > 0)
    pp = makePseudoPairs(z, dim, rows, queries, request, row_tasks,
                         hooks.group ? knnSharing(hooks.group) : nullptr);
  r.knn_seconds = pp.seconds;
  r.num_pairs = pp.pairs.size();
  r.num_covered = pp.covered_queries;
  log(round_name + ": " + std::to_string(rows.size()) + " demos embedded in " +
      formatDouble(r.embed_seconds) + " s, " + std::to_string(r.num_pairs) + " pseudo-pairs for " +
      std::to_string(r.num_covered) + " of " + std::to_string(r.num_unlabelled) +
      " unlabelled demos (k " + std::to_string(request.k) + ", " + request.selection + ", " +
      request.index + ") in " + formatDouble(r.knn_seconds) + " s");

  // A student cannot train on an empty round; refuse before anything is written.
  if (pp.pairs.empty() && r.num_pseudo_labelled == 0)
    throw DataError(round_name + ": selection '" + request.selection + "' with min_confidence " +
                    formatDouble(request.min_confidence) +
                    " leaves no pseudo-pair for any of the " + std::to_string(r.num_unlabelled) +
                    " unlabelled demos; lower min_confidence or use another selection");

  if (hooks.group && hooks.group->rank() != 0) {  // worker 0 scores and writes
    r.pairs = std::move(pp.pairs);
    r.seconds = secondsSince(t0);
    return r;
  }
  const std::vector<int> true_tasks = evaluationTasks(dataset, hooks);
  scoreAgainstTruth(r, pp, d, true_tasks, request.report_ks);
  if (!true_tasks.empty() && r.num_pseudo_labelled > 0) {
    std::size_t right = 0;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (d.is_unlabelled[i] && pseudo_tasks[i] >= 0 && pseudo_tasks[i] == true_tasks[rows[i]])
        ++right;
    r.pseudo_label_accuracy = static_cast<double>(right) / r.num_pseudo_labelled;
  }

  // Files: staged, then swapped in whole.
  const std::string staging = makeStagingDir(r.dir);
  try {
    const fs::path s(staging);
    writeEmbeddingsCsv((s / EMBEDDINGS_FILE).string(), dataset, rows, z, dim, &labels, true_tasks);
    writePairs((s / PAIRS_FILE).string(), dataset, pp, true_tasks);
    if (request.label_clusters > 0)
      withPseudoLabels(labels, dataset, rows, pseudo_tasks).save((s / PSEUDO_LABELS_FILE).string());
    r.seconds = secondsSince(t0);
    const std::string summary =
        summaryYaml(request, r, dataset, labels, embedder->config().seed, pp.pool_size);
    std::ofstream((s / SUMMARY_FILE).string()) << summary;
    if (!fs::exists(s / SUMMARY_FILE) || fs::file_size(s / SUMMARY_FILE) != summary.size())
      throw LearningError("cannot write " + (s / SUMMARY_FILE).string());
    if (hooks.before_commit) hooks.before_commit(staging);
    commitDir(staging, r.dir);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
  for (const std::string& f : roundFiles(request.label_clusters > 0))
    r.files.push_back((fs::path(r.dir) / f).string());
  r.pairs_file = (fs::path(r.dir) / PAIRS_FILE).string();
  if (request.label_clusters > 0) r.labels_file = (fs::path(r.dir) / PSEUDO_LABELS_FILE).string();
  r.pairs = std::move(pp.pairs);
  r.seconds = secondsSince(t0);
  log(round_name + ": TR@" + std::to_string(request.k) + " " +
      (r.tr_score < 0 ? std::string("n/a") : formatDouble(r.tr_score)) + ", " +
      formatDouble(r.seconds) + " s -> " + r.dir);
  return r;
}

}  // namespace ssosil_learning
