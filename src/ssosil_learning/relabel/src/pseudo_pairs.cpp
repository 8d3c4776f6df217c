// Pseudo-pairs made from embeddings (makePseudoPairs), and their scores against true tasks.
#include "ssosil_learning/relabel/relabeler.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/relabel/pair_selection.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace {

using Clock = std::chrono::steady_clock;

// Neighbours per demo in label propagation's graph: the usual setting of kNN-graph methods;
// a wide graph (the relabel's own k may be 200) would blur the tasks together.
constexpr std::size_t PROPAGATION_GRAPH_K = 10;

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

}  // namespace ssosil_learning
