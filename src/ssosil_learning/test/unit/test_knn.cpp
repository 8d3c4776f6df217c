#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

std::vector<float> randomEmbeddings(std::size_t n, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  std::vector<float> x(n * dim);
  for (float& v : x) v = normal(rng);
  return x;
}

// Squared L2 neighbours by brute force, self excluded, ties broken by index.
std::vector<std::vector<std::int64_t>> bruteForce(const std::vector<float>& x, int dim, int k) {
  const std::size_t n = x.size() / dim;
  std::vector<std::vector<std::int64_t>> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::pair<float, std::int64_t>> d;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      float s = 0;
      for (int c = 0; c < dim; ++c)
        s += (x[i * dim + c] - x[j * dim + c]) * (x[i * dim + c] - x[j * dim + c]);
      d.emplace_back(s, static_cast<std::int64_t>(j));
    }
    std::sort(d.begin(), d.end());
    for (int j = 0; j < k; ++j) out[i].push_back(d[j].second);
  }
  return out;
}

TEST(Knn, ExactIndexEqualsBruteForce) {
  const int dim = 8, k = 5;
  const auto x = randomEmbeddings(200, dim, 1);
  KnnOptions options;
  options.k = k;
  const KnnResult knn = nearestNeighbours(x, dim, options);
  const auto expected = bruteForce(x, dim, k);
  ASSERT_EQ(knn.num_items, 200u);
  for (std::size_t i = 0; i < 200; ++i)
    for (int j = 0; j < k; ++j) EXPECT_EQ(knn.neighbours(i)[j], expected[i][j]) << i << "," << j;
}

TEST(Knn, SelfIsNeverItsOwnNeighbourEvenWithDuplicates) {
  // Items 0..9 are identical: self ties with nine others at distance 0.
  const int dim = 4;
  std::vector<float> x(20 * dim, 0.f);
  const auto noise = randomEmbeddings(10, dim, 2);
  std::copy(noise.begin(), noise.end(), x.begin() + 10 * dim);
  KnnOptions options;
  options.k = 9;
  const KnnResult knn = nearestNeighbours(x, dim, options);
  for (std::size_t i = 0; i < 20; ++i)
    for (int j = 0; j < 9; ++j) EXPECT_NE(knn.neighbours(i)[j], static_cast<std::int64_t>(i));
  for (std::size_t i = 0; i < 10; ++i)
    for (int j = 0; j < 9; ++j) EXPECT_LT(knn.neighbours(i)[j], 10);
}

TEST(Knn, TrScoreOfKnownClustersIsHandComputed) {
  // Points on a line with distinct gaps (no ties): 0, 0.1, 0.3 | 10, 10.2.
  const std::vector<float> x = {0.f, 0.1f, 0.3f, 10.f, 10.2f};
  const std::vector<int> tasks = {0, 0, 1, 1, 1};
  KnnOptions options;
  options.k = 2;
  const KnnResult knn = nearestNeighbours(x, 1, options);
  // k=1 nearest: 0->1 (same), 1->0 (same), 2->1 (diff), 3->4 (same), 4->3 (same): 4/5.
  EXPECT_DOUBLE_EQ(trScore(knn, tasks, 1), 0.8);
  // k=2: 0->{1,2}: 1/2; 1->{0,2}: 1/2; 2->{1,0}: 0; 3->{4,2}: 2/2; 4->{3,2}: 2/2.
  EXPECT_DOUBLE_EQ(trScore(knn, tasks, 2), (0.5 + 0.5 + 0.0 + 1.0 + 1.0) / 5.0);
}

TEST(Knn, RetrievalByTaskNamesTheConfusedTask) {
  // On a line: task 0 apart; tasks 1 and 2 interleaved; task 3's one item nearest task 2;
  // the last item has no task (a neighbour, never scored).
  const std::vector<float> x = {0.f, 0.1f, 10.f, 10.4f, 10.5f, 10.9f, 20.f, -1.f};
  const std::vector<int> tasks = {0, 0, 1, 1, 2, 2, 3, -1};
  KnnOptions options;
  options.k = 1;
  const KnnResult knn = nearestNeighbours(x, 1, options);
  // Nearest: 0->1, 1->0, 2->3, 3->4 (task 2), 4->3 (task 1), 5->4, 6->5 (task 2).
  const auto by_task = retrievalByTask(knn, tasks);
  ASSERT_EQ(by_task.size(), 4u);
  const std::vector<std::tuple<int, std::size_t, double, int, std::size_t>> expected = {
      {0, 2, 1.0, -1, 0}, {1, 2, 0.5, 2, 1}, {2, 2, 0.5, 1, 1}, {3, 1, 0.0, 2, 1}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& [task, items, tr1, confused_with, confused] = expected[i];
    EXPECT_EQ(by_task[i].task, task);
    EXPECT_EQ(by_task[i].items, items) << task;
    EXPECT_DOUBLE_EQ(by_task[i].tr1, tr1) << task;
    EXPECT_EQ(by_task[i].confused_with, confused_with) << task;
    EXPECT_EQ(by_task[i].confused, confused) << task;
  }
  EXPECT_THROW(retrievalByTask(knn, {0, 1}), ConfigError);
}

TEST(Knn, PseudoPairsMapRowsToEpisodes) {
  const std::vector<float> x = {0.f, 0.1f, 5.f, 5.1f};
  KnnOptions options;
  options.k = 1;
  const KnnResult knn = nearestNeighbours(x, 1, options);
  const auto pairs = pseudoPairs(knn, {10, 11, 20, 21});
  ASSERT_EQ(pairs.size(), 4u);
  EXPECT_EQ(pairs[0], (std::pair<std::size_t, std::size_t>(10, 11)));
  EXPECT_EQ(pairs[2], (std::pair<std::size_t, std::size_t>(20, 21)));
}

TEST(Knn, ApproximateIndexesHaveHighRecall) {
  const int dim = 16, k = 10;
  const auto x = randomEmbeddings(3000, dim, 3);
  KnnOptions exact;
  exact.k = k;
  const KnnResult a = nearestNeighbours(x, dim, exact);
  for (const std::string index : {"ivf", "hnsw"}) {
    KnnOptions approx;
    approx.k = k;
    approx.index = index;
    approx.ivf_probe = 32;
    const KnnResult b = nearestNeighbours(x, dim, approx);
    std::size_t hits = 0;
    for (std::size_t i = 0; i < 3000; ++i) {
      EXPECT_EQ(std::count(b.neighbours(i), b.neighbours(i) + k, static_cast<std::int64_t>(i)), 0)
          << index;
      for (int j = 0; j < k; ++j)
        hits += std::count(b.neighbours(i), b.neighbours(i) + k, a.neighbours(i)[j]);
    }
    EXPECT_GT(static_cast<double>(hits) / (3000.0 * k), 0.9) << index;
  }
}

TEST(Knn, BadKIsRefused) {
  const auto x = randomEmbeddings(10, 2, 4);
  KnnOptions options;
  for (int k : {0, -1, 10, 11}) {
    options.k = k;
    EXPECT_THROW(nearestNeighbours(x, 2, options), ConfigError) << k;
  }
  options.k = 2;
  options.index = "lsh";
  EXPECT_THROW(nearestNeighbours(x, 2, options), ConfigError);
  options.index = "hnsw";
  options.hnsw_m = 1;
  EXPECT_THROW(nearestNeighbours(x, 2, options), ConfigError);
}

}  // namespace
}  // namespace ssosil_learning
