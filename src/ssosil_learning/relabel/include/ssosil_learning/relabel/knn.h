#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ssosil_learning {

// One kNN shared by cooperating processes (data-parallel workers): worker 0 builds the index
// and hands it to the others, each searches its share of the queries, and the rows are
// gathered, so every worker gets the result one process would.
struct KnnSharing {
  int rank = 0;
  int workers = 1;
  // Worker 0's bytes on every worker.
  std::function<std::string(const std::string& bytes)> share;
  // Every worker's result rows, in rank order, on every worker; `rows[r]` rows of k each.
  std::function<void(std::vector<std::int64_t>& ids, std::vector<float>& distances, int k,
                     const std::vector<std::size_t>& rows)>
      gather;
};

struct KnnOptions {
  int k = 10;  // neighbours per item, itself excluded; 0 < k < N
  // "flat": exact L2 (FAISS IndexFlatL2); "ivf" (IndexIVFFlat) or "hnsw" (IndexHNSWFlat):
  // approximate, for large sets. HNSW keeps its recall when an item's k neighbours spread over
  // many clusters, where IVF must visit many lists.
  std::string index = "flat";
  int ivf_lists = 0;   // ivf: inverted lists; 0 = about 4 * sqrt(N)
  int ivf_probe = 16;  // ivf: lists visited per query
  // ivf: k-means sees at most this many items per list (a seeded FAISS sample). FAISS's own
  // default, 256, makes a 1M-item build cluster every item: minutes on 2 cores.
  int ivf_train_per_list = 64;
  int ivf_iterations = 10;        // ivf: k-means iterations (FAISS's default 25; 10 suffices here)
  int hnsw_m = 32;                // hnsw: graph links per item
  int hnsw_ef_construction = 64;  // hnsw: candidate list while building
  int hnsw_ef_search = 0;         // hnsw: candidate list per query; 0 = 2 * (k + 1)
  int threads = 2;                // OpenMP threads FAISS may use
  std::shared_ptr<const KnnSharing> sharing;  // set: split over workers (results unchanged)

  void validate(std::size_t num_items) const;  // throws ConfigError naming the option
};

// The index names KnnOptions::index takes, and a check other option sets share.
constexpr const char* KNN_INDEX_NAMES = "'flat', 'ivf' or 'hnsw'";
bool isKnnIndex(const std::string& index);

// k nearest neighbours (L2) of every item among all items, the item itself excluded.
// Row i of `ids` / `distances` holds item i's neighbours, nearest first (squared L2).
struct KnnResult {
  std::size_t num_items = 0;
  int k = 0;
  std::vector<std::int64_t> ids;
  std::vector<float> distances;
  double build_seconds = 0.0;   // index train + add
  double search_seconds = 0.0;  // the queries

  const std::int64_t* neighbours(std::size_t i) const { return ids.data() + i * k; }
};

// `embeddings` is row-major [num_items x dim]. Throws ConfigError for a bad k / index.
KnnResult nearestNeighbours(const std::vector<float>& embeddings, int dim,
                            const KnnOptions& options);

// The same for some items only: row q holds item queries[q]'s k nearest neighbours among all
// items (item indices, itself excluded), so num_items of the result is queries.size().
// E.g. unlabelled demos searched among unlabelled and labelled ones, or a sample of queries.
// (pseudoPairs and trScore below take all-items results, whose rows are the items.)
KnnResult nearestNeighboursOf(const std::vector<float>& embeddings, int dim,
                              const std::vector<std::size_t>& queries, const KnnOptions& options);

// Every (item, neighbour) of the kNN result as a pseudo-pair of dataset episode indices:
// `items[i]` is the episode index of row i.
std::vector<std::pair<std::size_t, std::size_t>> pseudoPairs(const KnnResult& knn,
                                                             const std::vector<std::size_t>& items);

// TR@k from a kNN result: the share of each item's k neighbours with its task, averaged
// over items; `tasks[i]` is row i's true task (evaluation only).
double trScore(const KnnResult& knn, const std::vector<int>& tasks, int k);

// TR@1 split by true task, to see which tasks an embedding confuses: per task, its items'
// share whose nearest neighbour has their task, and the other task that most of the wrong
// nearest neighbours have (`confused_with` -1 when none is wrong; the lower task on a tie).
struct TaskRetrieval {
  int task = -1;
  std::size_t items = 0;
  double tr1 = 0.0;
  int confused_with = -1;
  std::size_t confused = 0;  // items whose nearest neighbour has task `confused_with`
};

// One entry per task present in `tasks` (row i's true task; rows with task < 0 are left
// out), in task order. Throws ConfigError when `tasks` does not match the kNN.
std::vector<TaskRetrieval> retrievalByTask(const KnnResult& knn, const std::vector<int>& tasks);

}  // namespace ssosil_learning
