#include "ssosil_learning/label/demo_proposal.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "ssosil_learning/relabel/demo_clusters.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

float squaredDistance(const float* a, const float* b, int dim) {
  float d = 0.0f;
  for (int j = 0; j < dim; ++j) d += (a[j] - b[j]) * (a[j] - b[j]);
  return d;
}

std::vector<std::size_t> byClusters(const std::vector<float>& x, int dim,
                                    const std::vector<std::size_t>& unlabelled,
                                    const ProposalRequest& request) {
  std::vector<float> rows;
  rows.reserve(unlabelled.size() * dim);
  for (const std::size_t i : unlabelled)
    rows.insert(rows.end(), x.begin() + i * dim, x.begin() + (i + 1) * dim);
  const DemoClusters clusters =
      clusterDemos(rows, dim, static_cast<int>(request.count), request.seed);
  // Each cluster's member nearest its centre; clusters are numbered largest first.
  std::vector<std::size_t> best(clusters.count, unlabelled.size());
  std::vector<float> best_d(clusters.count, std::numeric_limits<float>::infinity());
  for (std::size_t r = 0; r < unlabelled.size(); ++r) {
    const int c = clusters.cluster[r];
    const float d = squaredDistance(&rows[r * dim], &clusters.centroids[c * dim], dim);
    if (d < best_d[c]) best_d[c] = d, best[c] = r;
  }
  std::vector<std::size_t> out;
  for (int c = 0; c < clusters.count; ++c)
    if (best[c] < unlabelled.size()) out.push_back(unlabelled[best[c]]);
  return out;
}

std::vector<std::size_t> byFarthest(const std::vector<float>& x, int dim, std::size_t n,
                                    const std::vector<int>& row_tasks, std::size_t count) {
  // nearest[i]: squared distance from row i to the nearest chosen (labelled or proposed) row.
  std::vector<float> nearest(n, std::numeric_limits<float>::infinity());
  std::vector<char> taken(n, 0);
  auto choose = [&](std::size_t c) {
    taken[c] = 1;
    for (std::size_t i = 0; i < n; ++i)
      nearest[i] = std::min(nearest[i], squaredDistance(&x[i * dim], &x[c * dim], dim));
  };
  bool any_labelled = false;
  for (std::size_t i = 0; i < n; ++i)
    if (row_tasks[i] >= 0) choose(i), any_labelled = true;
  std::vector<std::size_t> out;
  if (!any_labelled) {
    std::vector<double> mean(dim, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < dim; ++j) mean[j] += x[i * dim + j] / static_cast<double>(n);
    std::vector<float> centre(mean.begin(), mean.end());
    std::size_t first = 0;
    float first_d = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const float d = squaredDistance(&x[i * dim], centre.data(), dim);
      if (d < first_d) first_d = d, first = i;
    }
    choose(first);
    out.push_back(first);
  }
  while (out.size() < count) {
    std::size_t pick = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!taken[i] && (pick == n || nearest[i] > nearest[pick])) pick = i;
    choose(pick);
    out.push_back(pick);
  }
  return out;
}

std::vector<std::size_t> byRandom(std::vector<std::size_t> unlabelled, std::size_t count,
                                  std::uint32_t seed) {
  // A partial Fisher-Yates from mt19937's raw output: the same choice on every standard
  // library (std::shuffle's is not specified).
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t left = unlabelled.size() - i;
    std::swap(unlabelled[i], unlabelled[i + static_cast<std::size_t>(rng() % left)]);
  }
  unlabelled.resize(count);
  return unlabelled;
}

}  // namespace

bool isProposalStrategy(const std::string& s) {
  return s == "clusters" || s == "farthest" || s == "random";
}

std::vector<std::size_t> proposeDemos(const std::vector<float>& embeddings, int dim,
                                      const std::vector<int>& row_tasks,
                                      const ProposalRequest& request) {
  if (!isProposalStrategy(request.strategy))
    throw ConfigError("propose: unknown strategy '" + request.strategy + "' (expected " +
                      PROPOSAL_STRATEGY_NAMES + ")");
  if (dim < 1 || embeddings.size() != row_tasks.size() * static_cast<std::size_t>(dim))
    throw ConfigError("propose: " + std::to_string(embeddings.size()) + " values for " +
                      std::to_string(row_tasks.size()) + " demos of dimension " +
                      std::to_string(dim));
  const std::size_t n = row_tasks.size();
  std::vector<std::size_t> unlabelled;
  for (std::size_t i = 0; i < n; ++i)
    if (row_tasks[i] < 0) unlabelled.push_back(i);
  if (request.count < 1 || request.count > unlabelled.size())
    throw ConfigError("propose: " + std::to_string(request.count) + " demos asked for, " +
                      std::to_string(unlabelled.size()) + " unlabelled (of " + std::to_string(n) +
                      ")");
  if (request.strategy == "clusters") {
    std::vector<std::size_t> out = byClusters(embeddings, dim, unlabelled, request);
    if (out.size() < request.count) {
      // Repeated demos can leave k-means fewer distinct clusters: the rest farthest-first.
      std::vector<int> chosen = row_tasks;
      for (const std::size_t i : out) chosen[i] = 0;
      const std::vector<std::size_t> more =
          byFarthest(embeddings, dim, n, chosen, request.count - out.size());
      out.insert(out.end(), more.begin(), more.end());
    }
    return out;
  }
  if (request.strategy == "farthest")
    return byFarthest(embeddings, dim, n, row_tasks, request.count);
  return byRandom(unlabelled, request.count, request.seed);
}

}  // namespace ssosil_learning
