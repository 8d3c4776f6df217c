#include "ssosil_learning/relabel/relabeler.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/ground_truth.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/distributed/worker_group.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/relabel/demo_clusters.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/relabel/encoder_view.h"
#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/relabel/pair_selection.h"
#include "ssosil_learning/relabel/pseudo_labels.h"
#include "ssosil_learning/relabel/retrieval_report.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* EMBEDDINGS_FILE = "embeddings.csv";
constexpr const char* PAIRS_FILE = "pseudo_pairs.csv";
constexpr const char* PSEUDO_LABELS_FILE = "pseudo_labels.yaml";
constexpr const char* SUMMARY_FILE = "relabel.yaml";
// Neighbours per demo in label propagation's graph: the usual setting of kNN-graph methods;
// a wide graph (the relabel's own k may be 200) would blur the tasks together.
constexpr std::size_t PROPAGATION_GRAPH_K = 10;

// The files of a complete round, as relabel.yaml lists them.
std::vector<std::string> roundFiles(bool pseudo_labels) {
  std::vector<std::string> files = {EMBEDDINGS_FILE, PAIRS_FILE, SUMMARY_FILE};
  if (pseudo_labels) files.push_back(PSEUDO_LABELS_FILE);
  return files;
}

// Ground truth for the scores: evaluation only, read after the pairs exist.
std::vector<int> evaluationTasks(const DemoDataset& dataset, const RelabelHooks& hooks) {
  const auto note = [&](const std::string& m) {
    if (hooks.log) hooks.log(m);
  };
  try {
    std::vector<int> tasks;
    if (hooks.true_tasks) {
      tasks = hooks.true_tasks(dataset);
    } else if (!dataset.dir().empty()) {
      tasks = readTrueTasks(dataset);
    } else {
      note("relabel: no ground truth for an in-memory dataset: TR scores are -1");
      return {};
    }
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

void writePairs(const std::string& path, const DemoDataset& dataset, const PseudoPairs& pp,
                const std::vector<int>& true_tasks) {
  // k * N lines (1.6 M for 8000 demos at k = 200); file names quoted once per episode.
  std::vector<std::string> names(dataset.numEpisodes());
  for (std::size_t e = 0; e < names.size(); ++e) names[e] = csvField(dataset.episode(e).file);
  const auto name = [&](std::size_t e) -> const std::string& { return names[e]; };
  BlockWriter out(path);
  std::string& buf = out.buffer();
  buf = "query_file,neighbour_file,query_episode,neighbour_episode,rank,distance,same_task\n";
  for (std::size_t i = 0; i < pp.pairs.size(); ++i) {
    const auto [a, b] = pp.pairs[i];
    buf += name(a);
    buf += ',';
    buf += name(b);
    buf += ',';
    appendInt(buf, static_cast<long long>(a));
    buf += ',';
    appendInt(buf, static_cast<long long>(b));
    buf += ',';
    appendInt(buf, pp.ranks[i]);
    buf += ',';
    appendFloat(buf, pp.distances[i]);
    buf += ',';
    if (!true_tasks.empty() && true_tasks[a] >= 0 && true_tasks[b] >= 0)
      buf += true_tasks[a] == true_tasks[b] ? '1' : '0';
    buf += '\n';
    out.flushIfFull();
  }
  out.close();
}

std::string summaryYaml(const RelabelRequest& req, const RelabelResult& r,
                        const DemoDataset& dataset, const LabelSet& labels, unsigned teacher_seed,
                        std::size_t pool_size) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "round" << YAML::Value << r.round;
  y << YAML::Key << "k" << YAML::Value << r.k;
  y << YAML::Key << "request" << YAML::Value << YAML::BeginMap;
  emitRelabelSettings(y, req);
  if (req.label_clusters > 0) y << YAML::Key << "seed" << YAML::Value << req.seed;
  y << YAML::Key << "threads" << YAML::Value << req.threads;
  y << YAML::Key << "report_ks" << YAML::Value << YAML::Flow << req.report_ks;
  y << YAML::EndMap;
  y << YAML::Key << "teacher_checkpoint" << YAML::Value << r.teacher_checkpoint;
  y << YAML::Key << "teacher_step" << YAML::Value << r.teacher_step;
  y << YAML::Key << "seed" << YAML::Value << teacher_seed;
  y << YAML::Key << "dataset_dir" << YAML::Value << absolutePath(dataset.dir());
  y << YAML::Key << "dataset_fingerprint" << YAML::Value << r.dataset_fingerprint;
  y << YAML::Key << "labels_fingerprint" << YAML::Value << labels.dataset_fingerprint;
  y << YAML::Key << "labelled_fraction" << YAML::Value << formatDouble(labels.labelled_fraction);
  y << YAML::Key << "num_demos" << YAML::Value << r.num_demos;
  y << YAML::Key << "num_labelled" << YAML::Value << r.num_labelled;
  y << YAML::Key << "num_unlabelled" << YAML::Value << r.num_unlabelled;
  y << YAML::Key << "pool_size" << YAML::Value << pool_size;
  y << YAML::Key << "num_pairs" << YAML::Value << r.num_pairs;
  y << YAML::Key << "num_covered" << YAML::Value << r.num_covered;
  if (req.label_clusters > 0) {
    y << YAML::Key << "num_pseudo_labelled" << YAML::Value << r.num_pseudo_labelled;
    y << YAML::Key << "pseudo_labels" << YAML::Value << PSEUDO_LABELS_FILE;
    // Evaluation only, like tr_score.
    y << YAML::Key << "pseudo_label_accuracy" << YAML::Value
      << formatDouble(r.pseudo_label_accuracy);
  }
  // Evaluation only: share of same-task pairs (-1: no ground truth) and TR@k of the queries.
  y << YAML::Key << "tr_score" << YAML::Value << formatDouble(r.tr_score);
  y << YAML::Key << "pseudo_task_accuracy" << YAML::Value << formatDouble(r.pseudo_task_accuracy);
  y << YAML::Key << "tr_scores" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, s] : r.tr_scores) y << YAML::Key << k << YAML::Value << formatDouble(s);
  y << YAML::EndMap;
  y << YAML::Key << "embed_seconds" << YAML::Value << formatDouble(r.embed_seconds);
  y << YAML::Key << "knn_seconds" << YAML::Value << formatDouble(r.knn_seconds);
  y << YAML::Key << "seconds" << YAML::Value << formatDouble(r.seconds);
  y << YAML::Key << "git_commit" << YAML::Value << r.git_commit;
  y << YAML::Key << "created" << YAML::Value << utcNow();
  y << YAML::Key << "files" << YAML::Value << YAML::Flow << roundFiles(req.label_clusters > 0);
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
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

// The inputs of makePseudoPairs, checked; returns the query rows (the unlabelled ones).
std::vector<std::size_t> checkPairInputs(const std::vector<float>& embeddings, int dim,
                                         const std::vector<std::size_t>& episodes,
                                         const std::vector<bool>& unlabelled,
                                         const RelabelRequest& request,
                                         const std::vector<int>& row_tasks) {
  if (dim <= 0 || embeddings.size() != episodes.size() * static_cast<std::size_t>(dim))
    throw ConfigError("relabel: embeddings are not episodes.size() x dim");
  if (unlabelled.size() != episodes.size())
    throw ConfigError("relabel: the unlabelled mask does not match the episodes");
  if (!isPairSelection(request.selection))
    throw ConfigError(std::string("relabel: selection must be ") + PAIR_SELECTION_NAMES +
                      ", got '" + request.selection + "'");
  if (selectionUsesLabels(request.selection) && row_tasks.size() != episodes.size())
    throw ConfigError("relabel: selection '" + request.selection +
                      "' needs the labelled demos' tasks (one per row)");
  std::vector<std::size_t> query_rows;
  for (std::size_t i = 0; i < episodes.size(); ++i)
    if (unlabelled[i]) query_rows.push_back(i);
  if (query_rows.empty()) throw DataError("relabel: no unlabelled demos to relabel");
  const std::size_t pool = request.neighbours == "unlabelled" ? query_rows.size() : episodes.size();
  if (request.k <= 0 || static_cast<std::size_t>(request.k) >= pool)
    throw ConfigError("relabel: k must be in [1, " + std::to_string(pool) + ") for a pool of " +
                      std::to_string(pool) + " " + request.neighbours + " demos, got " +
                      std::to_string(request.k));
  return query_rows;
}

// "propagation" / "kmeans": the pseudo-task of every row, from the labelled rows' tasks.
PseudoTasks pseudoTasksOf(const std::vector<float>& embeddings, int dim,
                          const std::vector<bool>& unlabelled, const RelabelRequest& request,
                          const std::vector<int>& row_tasks, const KnnOptions& knn_options) {
  std::vector<int> tasks(unlabelled.size(), -1);
  for (std::size_t i = 0; i < unlabelled.size(); ++i)
    if (!unlabelled[i]) tasks[i] = row_tasks[i];
  if (request.selection != "propagation") return seededKMeans(embeddings, dim, tasks);
  KnnOptions o = knn_options;
  o.k = static_cast<int>(std::min<std::size_t>(PROPAGATION_GRAPH_K, unlabelled.size() - 1));
  return propagateTasks(nearestNeighbours(embeddings, dim, o), tasks);
}

}  // namespace

PseudoPairs makePseudoPairs(const std::vector<float>& embeddings, int dim,
                            const std::vector<std::size_t>& episodes,
                            const std::vector<bool>& unlabelled, const RelabelRequest& request,
                            const std::vector<int>& row_tasks,
                            std::shared_ptr<const KnnSharing> sharing) {
  const std::vector<std::size_t> query_rows =
      checkPairInputs(embeddings, dim, episodes, unlabelled, request, row_tasks);
  const bool uses_labels = selectionUsesLabels(request.selection);
  const bool pool_is_queries = request.neighbours == "unlabelled";
  const std::size_t pool = pool_is_queries ? query_rows.size() : episodes.size();
  int report_k = 0;
  for (int rk : request.report_ks) report_k = std::max(report_k, rk);
  // Mutual pairs are a subset of the kNN pairs; pseudo-task selections look further for k
  // neighbours of the query's pseudo-task.
  const int candidates = uses_labels ? CANDIDATES_PER_PAIR * request.k : request.k;

  KnnOptions knn_options;
  knn_options.k = static_cast<int>(std::min<std::size_t>(std::max(candidates, report_k), pool - 1));
  knn_options.k = std::max(knn_options.k, request.k);
  knn_options.index = request.index;
  knn_options.ivf_lists = request.ivf_lists;
  knn_options.ivf_probe = request.ivf_probe;
  knn_options.threads = request.threads;
  knn_options.sharing = std::move(sharing);

  PseudoPairs out;
  out.pool_size = pool;
  out.search_k = knn_options.k;
  const auto t0 = Clock::now();
  std::vector<float> pool_z;  // the pool's rows, in pool order
  std::vector<std::size_t> pool_rows;
  if (pool_is_queries) {
    pool_rows = query_rows;
  } else {
    pool_rows.resize(episodes.size());
    for (std::size_t i = 0; i < episodes.size(); ++i) pool_rows[i] = i;
  }
  pool_z.resize(pool_rows.size() * dim);
  for (std::size_t p = 0; p < pool_rows.size(); ++p)
    std::copy_n(embeddings.data() + pool_rows[p] * dim, dim, pool_z.data() + p * dim);
  // Row q of `knn` is query q's neighbours, as pool indices.
  KnnResult knn = pool_is_queries ? nearestNeighbours(pool_z, dim, knn_options)
                                  : nearestNeighboursOf(pool_z, dim, query_rows, knn_options);
  std::vector<std::size_t> pool_index_of_row(episodes.size(), 0);
  for (std::size_t p = 0; p < pool_rows.size(); ++p) pool_index_of_row[pool_rows[p]] = p;

  // "mutual": each pool item's own first k neighbours; when the pool is the queries, their
  // search already holds them.
  KnnResult training_pool_knn;
  if (request.selection == "mutual" && !pool_is_queries) {
    KnnOptions o = knn_options;
    o.k = request.k;
    training_pool_knn = nearestNeighbours(pool_z, dim, o);
  }
  const KnnResult& pool_knn = pool_is_queries ? knn : training_pool_knn;
  const auto is_mutual = [&](std::size_t query_row, std::int64_t pool_id) {
    const std::int64_t q = static_cast<std::int64_t>(pool_index_of_row[query_row]);
    const std::int64_t* nb = pool_knn.neighbours(static_cast<std::size_t>(pool_id));
    return std::find(nb, nb + std::min(request.k, pool_knn.k), q) !=
           nb + std::min(request.k, pool_knn.k);
  };

  if (uses_labels) {
    PseudoTasks pt = pseudoTasksOf(embeddings, dim, unlabelled, request, row_tasks, knn_options);
    out.pseudo_tasks = std::move(pt.task);
    out.confidence = std::move(pt.confidence);
  }
  const auto confident = [&](std::size_t row) {
    return out.pseudo_tasks[row] >= 0 && out.confidence[row] >= request.min_confidence;
  };

  out.query_episodes.reserve(query_rows.size());
  out.search_neighbours.resize(query_rows.size() * out.search_k);
  out.pairs.reserve(query_rows.size() * request.k);
  for (std::size_t q = 0; q < query_rows.size(); ++q) {
    const std::size_t a = episodes[query_rows[q]];
    out.query_episodes.push_back(a);
    const bool self = request.selection == "self";
    const bool pair_neighbours = !self && (!uses_labels || confident(query_rows[q]));
    int kept = 0;
    if (self) {
      out.pairs.emplace_back(a, a);
      out.ranks.push_back(0);
      out.distances.push_back(0.0f);
      ++kept;
    }
    for (int j = 0; j < out.search_k; ++j) {
      const std::int64_t id = knn.neighbours(q)[j];
      const std::size_t row = id < 0 ? 0 : pool_rows[static_cast<std::size_t>(id)];
      const std::int64_t b = id < 0 ? -1 : static_cast<std::int64_t>(episodes[row]);
      out.search_neighbours[q * out.search_k + j] = b;
      if (b < 0 || !pair_neighbours || kept >= request.k || j >= candidates) continue;
      bool keep = true;
      if (request.selection == "mutual") keep = is_mutual(query_rows[q], id);
      if (uses_labels)
        keep = confident(row) && out.pseudo_tasks[row] == out.pseudo_tasks[query_rows[q]];
      if (!keep) continue;
      out.pairs.emplace_back(a, static_cast<std::size_t>(b));
      out.ranks.push_back(j + 1);
      out.distances.push_back(knn.distances[q * knn.k + j]);
      ++kept;
    }
    if (kept > 0) ++out.covered_queries;
  }
  out.seconds = secondsSince(t0);
  return out;
}

double pseudoPairPrecision(const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                           const std::vector<int>& true_tasks) {
  if (pairs.empty()) return -1.0;
  std::size_t same = 0;
  for (const auto& [a, b] : pairs) {
    if (a >= true_tasks.size() || b >= true_tasks.size())
      throw ConfigError("pseudoPairPrecision: episode beyond the true tasks");
    same += true_tasks[a] >= 0 && true_tasks[a] == true_tasks[b] ? 1 : 0;
  }
  return static_cast<double>(same) / pairs.size();
}

std::vector<std::pair<int, double>> queryRetrievalScores(const PseudoPairs& pp,
                                                         const std::vector<int>& true_tasks,
                                                         const std::vector<int>& ks) {
  std::vector<std::pair<int, double>> out;
  std::vector<std::size_t> known;
  for (std::size_t q = 0; q < pp.query_episodes.size(); ++q) {
    const std::size_t e = pp.query_episodes[q];
    if (e >= true_tasks.size()) throw ConfigError("queryRetrievalScores: episode beyond the tasks");
    if (true_tasks[e] >= 0) known.push_back(q);
  }
  if (known.empty() || pp.search_k <= 0) return out;
  std::set<int> capped;
  for (int k : ks) capped.insert(std::min(std::max(k, 1), pp.search_k));
  for (int k : capped) {
    double total = 0.0;
    for (std::size_t q : known) {
      const int task = true_tasks[pp.query_episodes[q]];
      int same = 0;
      for (int j = 0; j < k; ++j) {
        const std::int64_t b = pp.search_neighbours[q * pp.search_k + j];
        same += b >= 0 && true_tasks[static_cast<std::size_t>(b)] == task ? 1 : 0;
      }
      total += static_cast<double>(same) / k;
    }
    out.emplace_back(k, total / known.size());
  }
  return out;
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

bool relabelComplete(const std::string& dir) {
  recoverDir(dir);
  std::error_code ec;
  for (const std::string& f : roundFiles(false))
    if (!fs::is_regular_file(fs::path(dir) / f, ec)) return false;
  return true;
}

RelabelResult loadRelabelResult(const std::string& dir, const DemoDataset& dataset) {
  if (!relabelComplete(dir)) throw DataError("relabel result " + dir + " is missing or incomplete");
  RelabelResult r;
  r.dir = absolutePath(dir);
  const std::string summary = (fs::path(dir) / SUMMARY_FILE).string();
  try {
    const YAML::Node n = YAML::LoadFile(summary);
    r.round = n["round"].as<int>();
    r.k = n["k"].as<int>();
    r.teacher_checkpoint = n["teacher_checkpoint"].as<std::string>("");
    r.teacher_step = n["teacher_step"].as<std::int64_t>(0);
    r.dataset_fingerprint = n["dataset_fingerprint"].as<std::string>("");
    r.num_demos = n["num_demos"].as<std::size_t>(0);
    r.num_labelled = n["num_labelled"].as<std::size_t>(0);
    r.num_unlabelled = n["num_unlabelled"].as<std::size_t>(0);
    r.num_pairs = n["num_pairs"].as<std::size_t>(0);
    r.num_covered = n["num_covered"].as<std::size_t>(r.num_unlabelled);  // knn: every query
    r.tr_score = n["tr_score"].as<double>(-1.0);
    r.pseudo_task_accuracy = n["pseudo_task_accuracy"].as<double>(-1.0);
    r.num_pseudo_labelled = n["num_pseudo_labelled"].as<std::size_t>(0);
    r.pseudo_label_accuracy = n["pseudo_label_accuracy"].as<double>(-1.0);
    if (n["pseudo_labels"])
      r.labels_file = (fs::path(r.dir) / n["pseudo_labels"].as<std::string>()).string();
    if (const YAML::Node scores = n["tr_scores"])
      for (const auto& kv : scores)
        r.tr_scores.emplace_back(kv.first.as<int>(), kv.second.as<double>());
    r.embed_seconds = n["embed_seconds"].as<double>(0.0);
    r.knn_seconds = n["knn_seconds"].as<double>(0.0);
    r.seconds = n["seconds"].as<double>(0.0);
    r.git_commit = n["git_commit"].as<std::string>("unknown");
  } catch (const YAML::Exception& e) {
    throw DataError("relabel summary " + summary + ": " + e.what());
  }
  if (!r.dataset_fingerprint.empty() && r.dataset_fingerprint != dataset.fingerprint())
    throw DataError("relabel result " + dir + " was made on dataset " + r.dataset_fingerprint +
                    ", this one is " + dataset.fingerprint());

  // Pairs by file name: only the two file columns are read (same_task is evaluation only).
  const std::string pairs_path = (fs::path(dir) / PAIRS_FILE).string();
  std::ifstream in(pairs_path);
  std::string line;
  std::getline(in, line);
  const auto header = parseCsvLine(line);
  if (header.size() < 2 || header[0] != "query_file" || header[1] != "neighbour_file")
    throw DataError(pairs_path + ": not a pseudo-pair file (header '" + line + "')");
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const auto fields = parseCsvLine(line);
    if (fields.size() < 2)
      throw DataError(pairs_path + ":" + std::to_string(line_no) + ": too few fields");
    const long a = dataset.findEpisode(fields[0]);
    const long b = dataset.findEpisode(fields[1]);
    if (a < 0 || b < 0)
      throw DataError(pairs_path + ":" + std::to_string(line_no) + ": " +
                      (a < 0 ? fields[0] : fields[1]) + " is not in the dataset");
    r.pairs.emplace_back(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
  }
  if (r.pairs.size() != r.num_pairs)
    throw DataError(pairs_path + ": " + std::to_string(r.pairs.size()) + " pairs, " + summary +
                    " says " + std::to_string(r.num_pairs));
  for (const std::string& f : roundFiles(false)) r.files.push_back((fs::path(r.dir) / f).string());
  r.pairs_file = (fs::path(r.dir) / PAIRS_FILE).string();
  if (!r.labels_file.empty()) {
    if (!fs::is_regular_file(r.labels_file))
      throw DataError("relabel result " + dir + ": " + summary + " names " + r.labels_file +
                      ", which is missing");
    r.files.push_back(r.labels_file);
  }
  return r;
}

}  // namespace ssosil_learning
