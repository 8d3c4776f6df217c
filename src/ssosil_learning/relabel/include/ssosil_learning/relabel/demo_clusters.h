#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ssosil_learning {

// Demos grouped by an embedding: the page shows a group at a time, a relabel pseudo-labels one.
struct DemoClusters {
  int count = 0;
  std::vector<int> cluster;        // per row, in [0, count); 0 is the largest
  std::vector<std::size_t> sizes;  // per cluster
  std::vector<float> centroids;    // [count x dim]
};

// k-means (FAISS) of the rows of `embeddings` ([N x dim], row-major) into `count` clusters
// (at most N), seeded; clusters numbered by size, largest first (ties by their first row).
// Throws ConfigError for count < 1 or no rows.
DemoClusters clusterDemos(const std::vector<float>& embeddings, int dim, int count,
                          std::uint32_t seed);

}  // namespace ssosil_learning
