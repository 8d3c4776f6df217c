#include "ssosil_learning/relabel/demo_clusters.h"

#include <faiss/Clustering.h>
#include <faiss/IndexFlat.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

DemoClusters clusterDemos(const std::vector<float>& embeddings, int dim, int count,
                          std::uint32_t seed) {
  if (dim < 1 || embeddings.empty() || embeddings.size() % dim != 0)
    throw ConfigError("clusters: no demos to cluster");
  if (count < 1) throw ConfigError("clusters: " + std::to_string(count) + " clusters, needs >= 1");
  const std::size_t n = embeddings.size() / dim;
  const int k = static_cast<int>(std::min<std::size_t>(count, n));

  faiss::ClusteringParameters params;
  params.niter = 25;
  params.seed = static_cast<int>(seed);
  params.verbose = false;
  params.min_points_per_centroid = 1;  // few demos per cluster is the normal case here
  params.max_points_per_centroid = std::numeric_limits<int>::max();  // every demo, no sample
  faiss::Clustering clustering(dim, k, params);
  faiss::IndexFlatL2 index(dim);
  clustering.train(static_cast<faiss::Index::idx_t>(n), embeddings.data(), index);

  std::vector<faiss::Index::idx_t> nearest(n);
  std::vector<float> distances(n);
  index.search(static_cast<faiss::Index::idx_t>(n), embeddings.data(), 1, distances.data(),
               nearest.data());

  // Number by size, largest first; ties by the cluster's first row, so the order is fixed.
  std::vector<std::size_t> size(k, 0), first(k, n);
  for (std::size_t i = 0; i < n; ++i) {
    ++size[nearest[i]];
    first[nearest[i]] = std::min(first[nearest[i]], i);
  }
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return size[a] != size[b] ? size[a] > size[b] : first[a] < first[b];
  });
  std::vector<int> rank(k);
  for (int r = 0; r < k; ++r) rank[order[r]] = r;

  DemoClusters out;
  out.count = k;
  out.cluster.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.cluster[i] = rank[nearest[i]];
  out.sizes.resize(k);
  out.centroids.resize(static_cast<std::size_t>(k) * dim);
  for (int r = 0; r < k; ++r) {
    out.sizes[r] = size[order[r]];
    std::copy_n(clustering.centroids.begin() + static_cast<std::size_t>(order[r]) * dim, dim,
                out.centroids.begin() + static_cast<std::size_t>(r) * dim);
  }
  return out;
}

}  // namespace ssosil_learning
