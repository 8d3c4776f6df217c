#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ssosil_learning {

class DemoDataset;

// Demos grouped by an embedding, so a user names a group at a time.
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

// A label-free embedding, for a dataset without a trained encoder: each demo's last frame
// shrunk to side x side (area average), rgb in [0, 1], minus the dataset's mean. It groups
// demos by how their scene ends, a rough guide; a teacher's embedding groups them by task.
std::vector<float> lastFrameEmbedding(const DemoDataset& dataset, int side = 8);

}  // namespace ssosil_learning
