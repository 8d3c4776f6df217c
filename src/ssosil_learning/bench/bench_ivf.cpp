// bench_ivf: the approximate kNN indexes (IVF, HNSW) on many synthetic embeddings
// (bench_ivf --help).
#include <omp.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <unordered_set>
#include <vector>

#include <faiss/IndexFlat.h>
#include <faiss/IndexHNSW.h>
#include <faiss/IndexIVFFlat.h>

#include "ivf_bench_data.h"
#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/util/run_files.h"
#include "tool_cli.h"

namespace {

using Clock = std::chrono::steady_clock;

const char* DESCRIPTION =
    "The approximate kNN indexes (IVF, HNSW) on many synthetic embeddings.\n"
    "\n"
    "Synthetic z: a mixture of n / per_cluster Gaussians (per-dimension std `noise`) around\n"
    "random unit centres, each point normalised to unit length like the encoder's z. With 100\n"
    "points per cluster, fewer than k, a demo's 200 neighbours span several clusters, which is\n"
    "what makes IVF recall depend on the probe count (1000-point clusters give recall 1.0 at\n"
    "any probe count); --per-cluster 0: one isotropic Gaussian, the worst case. --latent D puts\n"
    "the mixture in a D-dim space mapped linearly to dim (a low intrinsic dimension, as an\n"
    "encoder's embeddings have). --like EMBEDDINGS.csv instead samples embeddings shaped like a\n"
    "trained encoder's: one Gaussian per true task with that task's mean and covariance in the\n"
    "file (a relabel's embeddings.csv), n / tasks points each, mapped into dim by a random\n"
    "orthonormal matrix (distances kept) and normalised to unit length. Prints, in one run:\n"
    "  1. exact FAISS search (IndexFlatL2) of a query sample: the ground truth and its time;\n"
    "  2. one IVF build (train + add, the settings of KnnOptions) and, for each probe count,\n"
    "     the sample's search time and recall@k against exact;\n"
    "  3. the core's nearestNeighboursOf (knn.h) with the smallest probe count reaching recall\n"
    "     0.95: build + search time, recall, and the all-vs-all search time extrapolated;\n"
    "  4. the same for HNSW (--hnsw-ef '' skips it): one build, each efSearch, then the core\n"
    "     with the smallest efSearch reaching recall 0.95.\n";

// "9" or "9,8" -> {9, 8}; every item must be an integer. The lists are read as text because
// CLI11 reads an empty value as {0}, and an empty --hnsw-ef means no HNSW.
std::vector<int> intList(const std::string& name, const std::string& text) {
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || errno != 0)
      throw ssosil_learning::cli::UsageError("--" + name + ": '" + item + "' is not an integer");
    out.push_back(static_cast<int>(v));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// Mean share of the exact k neighbours (self dropped) that `found` has.
double recall(const std::vector<std::vector<std::int64_t>>& exact, const std::int64_t* found,
              int stride, int k) {
  double total = 0;
  for (std::size_t q = 0; q < exact.size(); ++q) {
    const std::unordered_set<std::int64_t> truth(exact[q].begin(), exact[q].end());
    int hits = 0;
    for (int j = 0; j < k; ++j) hits += truth.count(found[q * stride + j]) ? 1 : 0;
    total += static_cast<double>(hits) / k;
  }
  return total / exact.size();
}

// Row q of a k+1 FAISS search with the query item itself removed, k kept.
std::vector<std::int64_t> dropSelf(const faiss::Index::idx_t* ids, int kk, std::int64_t self,
                                   int k) {
  std::vector<std::int64_t> out;
  for (int j = 0; j < kk && static_cast<int>(out.size()) < k; ++j)
    if (ids[j] >= 0 && ids[j] != self) out.push_back(ids[j]);
  return out;
}

// Searches the query sample with `index` (k + 1 neighbours, self dropped): recall@k
// against `exact` and the search time.
struct SampleSearch {
  double recall = 0.0;
  double seconds = 0.0;
};
SampleSearch searchSample(faiss::Index& index, const std::vector<float>& qx,
                          const std::vector<std::size_t>& queries,
                          const std::vector<std::vector<std::int64_t>>& exact, int k) {
  const int kk = k + 1;
  std::vector<faiss::Index::idx_t> ids(queries.size() * kk);
  std::vector<float> dist(queries.size() * kk);
  const auto t = Clock::now();
  index.search(static_cast<faiss::Index::idx_t>(queries.size()), qx.data(), kk, dist.data(),
               ids.data());
  SampleSearch out;
  out.seconds = ssosil_learning::secondsSince(t);
  std::vector<std::int64_t> found(queries.size() * k, -1);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const auto row = dropSelf(ids.data() + q * kk, kk, static_cast<std::int64_t>(queries[q]), k);
    std::copy(row.begin(), row.end(), found.begin() + q * k);
  }
  out.recall = recall(exact, found.data(), k, k);
  return out;
}

// The core's nearestNeighboursOf with `options` on the sample: times, recall, verdict.
void reportCore(const std::string& setting, const std::vector<float>& x, int dim,
                const std::vector<std::size_t>& queries,
                const std::vector<std::vector<std::int64_t>>& exact, double exact_s,
                const ssosil_learning::KnnOptions& options) {
  const ssosil_learning::KnnResult knn =
      ssosil_learning::nearestNeighboursOf(x, dim, queries, options);
  const double r = recall(exact, knn.ids.data(), options.k, options.k);
  const std::size_t n = x.size() / dim;
  std::cout << std::setprecision(2) << "core nearestNeighboursOf (" << options.index << ", "
            << setting << "): build " << knn.build_seconds << " s, search " << knn.search_seconds
            << " s for " << queries.size() << " queries, recall@" << options.k << " "
            << std::setprecision(4) << r << "; all-vs-all relabel of " << n
            << " extrapolated: " << std::setprecision(1)
            << knn.build_seconds + knn.search_seconds * static_cast<double>(n) / queries.size()
            << " s (exact: " << exact_s * static_cast<double>(n) / queries.size()
            << " s), ratio exact/" << options.index << " search " << exact_s / knn.search_seconds
            << "x (goal recall >= 0.95: " << (r >= 0.95 ? "met" : "NOT met") << ")" << std::endl;
}

// A seeded sample of distinct query items and their exact neighbours (FAISS IndexFlatL2).
struct QuerySample {
  std::vector<std::size_t> queries;
  std::vector<float> qx;                         // their embeddings, [queries x dim]
  std::vector<std::vector<std::int64_t>> exact;  // their k nearest other items
  double exact_s = 0.0;                          // the exact search's time
};

QuerySample exactSample(const std::vector<float>& x, int dim, std::size_t nq, int k,
                        unsigned seed) {
  using ssosil_learning::secondsSince;
  const std::size_t n = x.size() / dim;
  QuerySample s;
  s.queries.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.queries[i] = i;
  std::shuffle(s.queries.begin(), s.queries.end(), std::mt19937(seed + 1));
  s.queries.resize(std::min(nq, n));
  s.qx.resize(s.queries.size() * dim);
  for (std::size_t q = 0; q < s.queries.size(); ++q)
    std::copy_n(x.data() + s.queries[q] * dim, dim, s.qx.data() + q * dim);
  const int kk = k + 1;
  const auto t = Clock::now();
  faiss::IndexFlatL2 flat(dim);
  flat.add(static_cast<faiss::Index::idx_t>(n), x.data());
  std::vector<faiss::Index::idx_t> ids(s.queries.size() * kk);
  std::vector<float> dist(s.queries.size() * kk);
  flat.search(static_cast<faiss::Index::idx_t>(s.queries.size()), s.qx.data(), kk, dist.data(),
              ids.data());
  s.exact_s = secondsSince(t);
  s.exact.resize(s.queries.size());
  for (std::size_t q = 0; q < s.queries.size(); ++q)
    s.exact[q] = dropSelf(ids.data() + q * kk, kk, static_cast<std::int64_t>(s.queries[q]), k);
  std::cout << "exact (FAISS IndexFlatL2): " << s.queries.size() << " queries in " << s.exact_s
            << " s = " << std::setprecision(0) << s.queries.size() / s.exact_s
            << " queries/s; all-vs-all extrapolated " << std::setprecision(1)
            << s.exact_s * n / s.queries.size() << " s" << std::endl;
  return s;
}

// One IVF index searched with each probe count; returns the first that reaches recall 0.95
// (else the last); every one is reported.
int benchIvf(const std::vector<float>& x, int dim, const QuerySample& s, int k, int lists,
             int train_per_list, int iterations, const std::vector<int>& probes) {
  using ssosil_learning::secondsSince;
  const std::size_t n = x.size() / dim;
  auto t = Clock::now();
  faiss::IndexFlatL2 coarse(dim);
  faiss::IndexIVFFlat ivf(&coarse, dim, lists, faiss::METRIC_L2);
  ivf.cp.max_points_per_centroid = train_per_list;
  ivf.cp.niter = iterations;
  ivf.train(static_cast<faiss::Index::idx_t>(n), x.data());
  const double train_s = secondsSince(t);
  t = Clock::now();
  ivf.add(static_cast<faiss::Index::idx_t>(n), x.data());
  const double add_s = secondsSince(t);
  std::cout << std::setprecision(2) << "IVF build: train " << train_s << " s (k-means on "
            << std::min<std::size_t>(n, static_cast<std::size_t>(lists) * train_per_list)
            << " points) + add " << add_s << " s = " << train_s + add_s << " s" << std::endl;
  int chosen = -1;
  for (int p : probes) {
    ivf.nprobe = static_cast<std::size_t>(p);
    const SampleSearch r = searchSample(ivf, s.qx, s.queries, s.exact, k);
    std::cout << "  probe " << std::setw(4) << p << ": recall@" << k << " " << std::setprecision(4)
              << r.recall << ", " << std::setprecision(3) << r.seconds << " s ("
              << std::setprecision(0) << s.queries.size() / r.seconds
              << " queries/s), speed-up over exact " << std::setprecision(1)
              << s.exact_s / r.seconds << "x; all-vs-all extrapolated "
              << r.seconds * n / s.queries.size() << " s" << std::endl;
    if (chosen < 0 && r.recall >= 0.95) chosen = p;
  }
  if (chosen >= 0) return chosen;
  std::cout << "no probe count reached recall 0.95: try larger --probes" << std::endl;
  return probes.back();
}

// One HNSW graph searched with each efSearch; returns the first that reaches recall 0.95
// (else the last); every one is reported.
int benchHnsw(const std::vector<float>& x, int dim, const QuerySample& s, int k, int m, int efc,
              const std::vector<int>& efs) {
  const int kk = k + 1;
  const auto t = Clock::now();
  faiss::IndexHNSWFlat hnsw(dim, m, faiss::METRIC_L2);
  hnsw.hnsw.efConstruction = efc;
  hnsw.add(static_cast<faiss::Index::idx_t>(x.size() / dim), x.data());
  std::cout << std::setprecision(2) << "HNSW build (M " << m << ", efConstruction " << efc
            << "): " << ssosil_learning::secondsSince(t) << " s" << std::endl;
  int chosen = -1;
  for (int ef : efs) {
    hnsw.hnsw.efSearch = std::max(ef, kk);
    const SampleSearch r = searchSample(hnsw, s.qx, s.queries, s.exact, k);
    std::cout << "  efSearch " << std::setw(4) << hnsw.hnsw.efSearch << ": recall@" << k << " "
              << std::setprecision(4) << r.recall << ", " << std::setprecision(3) << r.seconds
              << " s (" << std::setprecision(0) << s.queries.size() / r.seconds
              << " queries/s), speed-up over exact " << std::setprecision(1)
              << s.exact_s / r.seconds << "x" << std::endl;
    if (chosen < 0 && r.recall >= 0.95) chosen = hnsw.hnsw.efSearch;
  }
  if (chosen >= 0) return chosen;
  std::cout << "no efSearch reached recall 0.95: try larger --hnsw-ef" << std::endl;
  return std::max(efs.back(), kk);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  CLI::App app(DESCRIPTION, "bench_ivf");
  const KnnOptions defaults;
  std::size_t n = 1000000, nq = 1000;
  int dim = 128, k = 200, latent = 0, lists_opt = 0, threads = 2;
  int train_per_list = defaults.ivf_train_per_list, iterations = defaults.ivf_iterations;
  int hnsw_m = defaults.hnsw_m, hnsw_efc = defaults.hnsw_ef_construction;
  long per_cluster = 100;
  long seed_arg = 0;  // long: a negative --seed is taken modulo 2^32, not refused
  double noise = 0.05;
  std::string like, probes_text = "8,16,32,64", hnsw_ef_text = "256,512";
  app.add_option("--n", n, "embeddings")->capture_default_str();
  app.add_option("--dim", dim, "embedding dimension")->capture_default_str();
  app.add_option("--k", k, "neighbours per query")->capture_default_str();
  app.add_option("--queries", nq, "size of the query sample")->capture_default_str();
  app.add_option("--per-cluster", per_cluster, "points per Gaussian; 0: one isotropic Gaussian")
      ->capture_default_str();
  app.add_option("--noise", noise, "per-dimension std around a cluster centre")
      ->capture_default_str();
  app.add_option("--latent", latent, "dimension of the mixture's space; 0: dim itself")
      ->capture_default_str();
  app.add_option("--like", like, "embeddings.csv whose per-task Gaussians are sampled instead");
  app.add_option("--lists", lists_opt, "IVF lists; 0: 4 sqrt(n)")->capture_default_str();
  app.add_option("--train-per-list", train_per_list, "IVF k-means training points per list")
      ->capture_default_str();
  app.add_option("--iterations", iterations, "IVF k-means iterations")->capture_default_str();
  app.add_option("--probes", probes_text, "IVF probe counts tried, comma-separated")
      ->type_name("INT[,INT...]")
      ->capture_default_str();
  app.add_option("--hnsw-ef", hnsw_ef_text,
                 "HNSW efSearch values tried, comma-separated; '': no HNSW")
      ->type_name("INT[,INT...]")
      ->capture_default_str();
  app.add_option("--hnsw-m", hnsw_m, "HNSW graph links per item")->capture_default_str();
  app.add_option("--hnsw-efc", hnsw_efc, "HNSW efConstruction")->capture_default_str();
  app.add_option("--threads", threads, "OpenMP (FAISS) threads")->capture_default_str();
  app.add_option("--seed", seed_arg, "seed of the embeddings and of the query sample")
      ->capture_default_str();
  return cli::runTool(app, argc, argv, [&] {
    const int clusters =
        per_cluster > 0 ? static_cast<int>(std::max<long>(1, static_cast<long>(n) / per_cluster))
                        : 0;
    const unsigned seed = static_cast<unsigned>(seed_arg);
    const int lists = lists_opt > 0
                          ? lists_opt
                          : std::max(1, static_cast<int>(4 * std::sqrt(static_cast<double>(n))));
    const std::vector<int> probes = intList("probes", probes_text);
    const std::vector<int> hnsw_efs =
        hnsw_ef_text.empty() ? std::vector<int>{} : intList("hnsw-ef", hnsw_ef_text);
    omp_set_num_threads(threads);

    std::cout << "bench_ivf: n=" << n << " dim=" << dim << " k=" << k << " queries=" << nq;
    if (like.empty())
      std::cout << " clusters=" << clusters << " noise=" << noise << " latent=" << latent;
    else
      std::cout << " like=" << like;
    std::cout << " lists=" << lists << " train_per_list=" << train_per_list
              << " iterations=" << iterations << " threads=" << threads << " seed=" << seed
              << std::endl;
    auto t = Clock::now();
    std::vector<float> x;
    if (like.empty()) {
      x = ivf_bench::makeEmbeddings(n, dim, clusters, noise, latent, seed);
    } else {
      const auto by_task = ivf_bench::readEmbeddingsByTask(like);
      std::size_t rows = 0;
      for (const auto& entry : by_task) rows += entry.second.size();
      std::cout << like << ": " << rows << " embeddings of " << by_task.size()
                << " tasks, dimension " << by_task.begin()->second.front().size() << std::endl;
      x = ivf_bench::sampleLike(by_task, n, dim, seed);
    }
    std::cout << "synthesised " << n << "x" << dim << " in " << std::fixed << std::setprecision(2)
              << secondsSince(t) << " s" << std::endl;

    const QuerySample sample = exactSample(x, dim, nq, k, seed);

    const int chosen = benchIvf(x, dim, sample, k, lists, train_per_list, iterations, probes);

    // The core's own path with the chosen probe count, then with the chosen efSearch.
    KnnOptions options;
    options.k = k;
    options.index = "ivf";
    options.ivf_lists = lists;
    options.ivf_probe = chosen;
    options.ivf_train_per_list = train_per_list;
    options.ivf_iterations = iterations;
    options.threads = threads;
    reportCore("probe " + std::to_string(chosen), x, dim, sample.queries, sample.exact,
               sample.exact_s, options);
    if (hnsw_efs.empty()) return 0;

    const int chosen_ef = benchHnsw(x, dim, sample, k, hnsw_m, hnsw_efc, hnsw_efs);
    KnnOptions hopt;
    hopt.k = k;
    hopt.index = "hnsw";
    hopt.hnsw_m = hnsw_m;
    hopt.hnsw_ef_construction = hnsw_efc;
    hopt.hnsw_ef_search = chosen_ef;
    hopt.threads = threads;
    reportCore("efSearch " + std::to_string(chosen_ef), x, dim, sample.queries, sample.exact,
               sample.exact_s, hopt);
    return 0;
  });
}
