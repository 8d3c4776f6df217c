#include "ssosil_learning/relabel/knn.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include <faiss/IndexFlat.h>
#include <faiss/IndexHNSW.h>
#include <faiss/IndexIVFFlat.h>
#include <faiss/impl/io.h>
#include <faiss/index_io.h>

#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

bool isKnnIndex(const std::string& index) {
  return index == "flat" || index == "ivf" || index == "hnsw";
}

void KnnOptions::validate(std::size_t num_items) const {
  if (k <= 0 || static_cast<std::size_t>(k) >= num_items)
    throw ConfigError("k must be in [1, " + std::to_string(num_items) + ") for " +
                      std::to_string(num_items) + " demos, got " + std::to_string(k));
  if (!isKnnIndex(index))
    throw ConfigError(std::string("index must be ") + KNN_INDEX_NAMES + ", got '" + index + "'");
  if (ivf_lists < 0) throw ConfigError("ivf_lists must be >= 0");
  if (ivf_probe <= 0) throw ConfigError("ivf_probe must be > 0");
  if (ivf_train_per_list <= 0) throw ConfigError("ivf_train_per_list must be > 0");
  if (ivf_iterations <= 0) throw ConfigError("ivf_iterations must be > 0");
  if (hnsw_m < 2) throw ConfigError("hnsw_m must be >= 2");
  if (hnsw_ef_construction <= 0) throw ConfigError("hnsw_ef_construction must be > 0");
  if (hnsw_ef_search < 0) throw ConfigError("hnsw_ef_search must be >= 0");
  if (threads <= 0) throw ConfigError("threads must be > 0");
}

namespace {

using Clock = std::chrono::steady_clock;

// Builds the index over all n items and searches the rows `queries` (null: every item, in
// order). Row q's self is item queries[q] (or q).
KnnResult search(const std::vector<float>& embeddings, int dim,
                 const std::vector<std::size_t>* queries, const KnnOptions& options) {
  if (dim <= 0 || embeddings.size() % static_cast<std::size_t>(dim) != 0)
    throw ConfigError("embeddings are not a whole number of rows of dim " + std::to_string(dim));
  const std::size_t n = embeddings.size() / dim;
  options.validate(n);
  const std::size_t nq = queries ? queries->size() : n;
  std::vector<float> query_rows;  // a copy only for a subset of the items
  if (queries) {
    query_rows.resize(nq * dim);
    for (std::size_t q = 0; q < nq; ++q) {
      if ((*queries)[q] >= n)
        throw ConfigError("query " + std::to_string((*queries)[q]) + " is not one of the " +
                          std::to_string(n) + " items");
      std::copy_n(embeddings.data() + (*queries)[q] * dim, dim, query_rows.data() + q * dim);
    }
  }
  const float* query_data = queries ? query_rows.data() : embeddings.data();
  omp_set_num_threads(options.threads);
  const KnnSharing* sharing =
      options.sharing && options.sharing->workers > 1 ? options.sharing.get() : nullptr;

  const auto t_build = Clock::now();
  faiss::IndexFlatL2 flat(dim);
  std::unique_ptr<faiss::IndexIVFFlat> ivf;
  std::unique_ptr<faiss::IndexHNSWFlat> hnsw;
  faiss::Index* index = &flat;
  if (options.index == "ivf") {
    const int lists = options.ivf_lists > 0
                          ? options.ivf_lists
                          : std::max(1, static_cast<int>(4 * std::sqrt(static_cast<double>(n))));
    ivf = std::make_unique<faiss::IndexIVFFlat>(&flat, dim, lists, faiss::METRIC_L2);
    ivf->cp.max_points_per_centroid = options.ivf_train_per_list;
    ivf->cp.niter = options.ivf_iterations;
    ivf->verbose = false;
    if (!sharing || sharing->rank == 0)  // the others get worker 0's index below
      ivf->train(static_cast<faiss::Index::idx_t>(n), embeddings.data());
    ivf->nprobe = static_cast<std::size_t>(options.ivf_probe);
    index = ivf.get();
  } else if (options.index == "hnsw") {
    hnsw = std::make_unique<faiss::IndexHNSWFlat>(dim, options.hnsw_m, faiss::METRIC_L2);
    hnsw->hnsw.efConstruction = options.hnsw_ef_construction;
    // The candidate list must hold at least the k + 1 results asked for.
    hnsw->hnsw.efSearch = std::max(
        options.hnsw_ef_search > 0 ? options.hnsw_ef_search : 2 * (options.k + 1), options.k + 1);
    index = hnsw.get();
  }
  std::unique_ptr<faiss::Index> shared;  // the index worker 0 built, on the other workers
  if (!sharing || sharing->rank == 0)
    index->add(static_cast<faiss::Index::idx_t>(n), embeddings.data());
  if (sharing) {  // built once: worker 0's index, serialised, on every worker
    faiss::VectorIOWriter writer;
    if (sharing->rank == 0) faiss::write_index(index, &writer);
    const std::string bytes = sharing->share(std::string(writer.data.begin(), writer.data.end()));
    if (sharing->rank != 0) {
      faiss::VectorIOReader reader;
      reader.data.assign(bytes.begin(), bytes.end());
      shared.reset(faiss::read_index(&reader));
      index = shared.get();
      if (auto* read_ivf = dynamic_cast<faiss::IndexIVF*>(index))
        read_ivf->nprobe = static_cast<std::size_t>(options.ivf_probe);
      if (auto* read_hnsw = dynamic_cast<faiss::IndexHNSW*>(index))
        read_hnsw->hnsw.efSearch = hnsw ? hnsw->hnsw.efSearch : read_hnsw->hnsw.efSearch;
    }
  }
  KnnResult result;
  result.build_seconds = secondsSince(t_build);

  // This worker's queries [q0, q1): all of them without sharing.
  std::size_t q0 = 0, q1 = nq;
  std::vector<std::size_t> rows_of(sharing ? sharing->workers : 1, nq);
  if (sharing) {
    for (int r = 0; r < sharing->workers; ++r)
      rows_of[r] = nq / sharing->workers + (static_cast<std::size_t>(r) < nq % sharing->workers);
    for (int r = 0; r < sharing->rank; ++r) q0 += rows_of[r];
    q1 = q0 + rows_of[sharing->rank];
  }

  // One extra neighbour, because an item is (almost always) its own nearest.
  const auto t_search = Clock::now();
  const int kk = options.k + 1;
  const std::size_t mine = q1 - q0;
  std::vector<faiss::Index::idx_t> raw_ids(mine * kk);
  std::vector<float> raw_dist(mine * kk);
  if (mine > 0)
    index->search(static_cast<faiss::Index::idx_t>(mine), query_data + q0 * dim, kk,
                  raw_dist.data(), raw_ids.data());

  result.num_items = nq;
  result.k = options.k;
  result.ids.resize(mine * options.k);
  result.distances.resize(mine * options.k);
  for (std::size_t i = 0; i < mine; ++i) {
    const std::size_t self = queries ? (*queries)[q0 + i] : q0 + i;
    int out = 0;
    for (int j = 0; j < kk && out < options.k; ++j) {
      const faiss::Index::idx_t id = raw_ids[i * kk + j];
      // Drop the item itself (ties may place it anywhere) and empty slots (approximate).
      if (id < 0 || static_cast<std::size_t>(id) == self) continue;
      result.ids[i * options.k + out] = id;
      result.distances[i * options.k + out] = raw_dist[i * kk + j];
      ++out;
    }
    for (; out < options.k; ++out) {  // an approximate index found fewer than k: missing
      result.ids[i * options.k + out] = -1;
      result.distances[i * options.k + out] = INFINITY;
    }
  }
  if (sharing) sharing->gather(result.ids, result.distances, options.k, rows_of);
  result.search_seconds = secondsSince(t_search);
  return result;
}

}  // namespace

KnnResult nearestNeighbours(const std::vector<float>& embeddings, int dim,
                            const KnnOptions& options) {
  return search(embeddings, dim, nullptr, options);
}

KnnResult nearestNeighboursOf(const std::vector<float>& embeddings, int dim,
                              const std::vector<std::size_t>& queries, const KnnOptions& options) {
  return search(embeddings, dim, &queries, options);
}

std::vector<std::pair<std::size_t, std::size_t>> pseudoPairs(
    const KnnResult& knn, const std::vector<std::size_t>& items) {
  if (items.size() != knn.num_items)
    throw ConfigError("pseudoPairs: " + std::to_string(items.size()) + " items for a kNN of " +
                      std::to_string(knn.num_items));
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  pairs.reserve(knn.num_items * knn.k);
  for (std::size_t i = 0; i < knn.num_items; ++i)
    for (int j = 0; j < knn.k; ++j) {
      const std::int64_t id = knn.neighbours(i)[j];
      if (id >= 0) pairs.emplace_back(items[i], items[static_cast<std::size_t>(id)]);
    }
  return pairs;
}

double trScore(const KnnResult& knn, const std::vector<int>& tasks, int k) {
  if (tasks.size() != knn.num_items)
    throw ConfigError("trScore: " + std::to_string(tasks.size()) + " tasks for a kNN of " +
                      std::to_string(knn.num_items));
  if (k <= 0 || k > knn.k)
    throw ConfigError("trScore: k must be in [1, " + std::to_string(knn.k) + "]");
  double total = 0.0;
  for (std::size_t i = 0; i < knn.num_items; ++i) {
    int same = 0;
    for (int j = 0; j < k; ++j) {
      const std::int64_t id = knn.neighbours(i)[j];
      same += id >= 0 && tasks[static_cast<std::size_t>(id)] == tasks[i] ? 1 : 0;
    }
    total += static_cast<double>(same) / k;
  }
  return knn.num_items ? total / knn.num_items : 0.0;
}

std::vector<TaskRetrieval> retrievalByTask(const KnnResult& knn, const std::vector<int>& tasks) {
  if (tasks.size() != knn.num_items)
    throw ConfigError("retrievalByTask: " + std::to_string(tasks.size()) + " tasks for a kNN of " +
                      std::to_string(knn.num_items));
  if (knn.k < 1) throw ConfigError("retrievalByTask: the kNN has no neighbours");
  // task -> (items, hits, wrong neighbours' task -> count); std::map keeps task order.
  struct Tally {
    std::size_t items = 0, hits = 0;
    std::map<int, std::size_t> wrong;
  };
  std::map<int, Tally> by_task;
  for (std::size_t i = 0; i < knn.num_items; ++i) {
    if (tasks[i] < 0) continue;
    Tally& t = by_task[tasks[i]];
    ++t.items;
    const std::int64_t id = knn.neighbours(i)[0];
    const int other = id >= 0 ? tasks[static_cast<std::size_t>(id)] : -1;
    if (other == tasks[i])
      ++t.hits;
    else
      ++t.wrong[other];
  }
  std::vector<TaskRetrieval> out;
  for (const auto& [task, t] : by_task) {
    TaskRetrieval r;
    r.task = task;
    r.items = t.items;
    r.tr1 = static_cast<double>(t.hits) / t.items;
    for (const auto& [other, count] : t.wrong)
      if (other >= 0 && count > r.confused) {
        r.confused_with = other;
        r.confused = count;
      }
    out.push_back(r);
  }
  return out;
}

}  // namespace ssosil_learning
