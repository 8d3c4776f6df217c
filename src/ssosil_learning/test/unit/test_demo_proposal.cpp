// Which demos to label next, on hand-made embeddings whose clusters and centres are known.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "ssosil_learning/label/demo_proposal.h"
#include "ssosil_learning/relabel/demo_clusters.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

// Four clusters of 9 points in 2-d around (0, 0), (10, 0), (0, 10), (10, 10): row 9c + 4 is
// the centre itself, the others sit on a ring of radius 1 (cluster 3's wider, radius 2).
struct Blobs {
  std::vector<float> x;
  int dim = 2;
  std::size_t n() const { return x.size() / 2; }
  static std::size_t centre(int c) { return 9 * c + 4; }
  static int clusterOf(std::size_t row) { return static_cast<int>(row / 9); }
};

Blobs blobs() {
  const float cx[] = {0, 10, 0, 10}, cy[] = {0, 0, 10, 10}, radius[] = {1, 1, 1, 2};
  Blobs b;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 9; ++k) {
      const float a = (k < 4 ? k : k - 1) * 0.7853982f;  // 8 points every 45 degrees
      const float r = k == 4 ? 0.0f : radius[c];
      b.x.push_back(cx[c] + r * std::cos(a));
      b.x.push_back(cy[c] + r * std::sin(a));
    }
  return b;
}

std::vector<std::size_t> propose(const Blobs& b, const std::vector<int>& tasks,
                                 const std::string& strategy, std::size_t count,
                                 std::uint32_t seed = 0) {
  ProposalRequest r;
  r.strategy = strategy;
  r.count = count;
  r.seed = seed;
  return proposeDemos(b.x, b.dim, tasks, r);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const LearningError& e) {
    return e.what();
  }
  return "";
}

TEST(DemoClusters, FindsTheBlobsLargestFirst) {
  Blobs b = blobs();
  b.x.insert(b.x.end(), {10.5f, 10.5f, 9.5f, 9.5f});  // cluster 3 gets two more rows
  const DemoClusters c = clusterDemos(b.x, b.dim, 4, 1);
  ASSERT_EQ(c.count, 4);
  EXPECT_EQ(c.sizes, (std::vector<std::size_t>{11, 9, 9, 9}));
  for (std::size_t i = 0; i < 36; ++i)
    EXPECT_EQ(c.cluster[i], c.cluster[Blobs::centre(Blobs::clusterOf(i))]) << i;
  EXPECT_EQ(c.cluster[Blobs::centre(3)], 0);
  EXPECT_NEAR(c.centroids[0], 10.0f, 1e-4f);
  EXPECT_NEAR(c.centroids[1], 10.0f, 1e-4f);
  // More clusters than rows: one per row.
  EXPECT_EQ(clusterDemos(std::vector<float>{0, 0, 1, 1}, 2, 5, 0).count, 2);
  EXPECT_NE(errorOf([] { clusterDemos({}, 2, 3, 0); }).find("no demos"), std::string::npos);
}

TEST(DemoProposal, ClustersProposeEachClustersCentre) {
  const Blobs b = blobs();
  const std::vector<std::size_t> got = propose(b, std::vector<int>(b.n(), -1), "clusters", 4, 3);
  const std::set<std::size_t> want{Blobs::centre(0), Blobs::centre(1), Blobs::centre(2),
                                   Blobs::centre(3)};
  EXPECT_EQ(std::set<std::size_t>(got.begin(), got.end()), want);
}

TEST(DemoProposal, FarthestCoversTheClustersNoLabelReaches) {
  const Blobs b = blobs();
  std::vector<int> tasks(b.n(), -1);
  tasks[Blobs::centre(0)] = 0;  // cluster 0 is labelled
  const std::vector<std::size_t> got = propose(b, tasks, "farthest", 3);
  std::set<int> clusters;
  for (const std::size_t i : got) clusters.insert(Blobs::clusterOf(i));
  EXPECT_EQ(clusters, (std::set<int>{1, 2, 3}));
  // The first: cluster 3's ring point farthest from (0, 0).
  EXPECT_EQ(got[0], 9u * 3 + 0 + 1);
  // Without labels it starts at the demo nearest the mean, then goes far.
  EXPECT_EQ(propose(b, std::vector<int>(b.n(), -1), "farthest", 1).size(), 1u);
}

TEST(DemoProposal, RandomIsSeededAndNeverALabelledDemo) {
  const Blobs b = blobs();
  std::vector<int> tasks(b.n(), -1);
  for (std::size_t i = 0; i < 30; ++i) tasks[i] = 0;
  const std::vector<std::size_t> a = propose(b, tasks, "random", 6, 5);
  EXPECT_EQ(a, propose(b, tasks, "random", 6, 5));
  EXPECT_NE(a, propose(b, tasks, "random", 6, 6));
  EXPECT_EQ(std::set<std::size_t>(a.begin(), a.end()).size(), 6u);
  for (const std::size_t i : a) EXPECT_GE(i, 30u);
}

TEST(DemoProposal, EveryStrategyProposesDistinctUnlabelledDemos) {
  const Blobs b = blobs();
  std::vector<int> tasks(b.n(), -1);
  tasks[0] = 0;
  tasks[20] = 1;
  for (const std::string s : {"clusters", "farthest", "random"}) {
    const std::vector<std::size_t> got = propose(b, tasks, s, 10);
    EXPECT_EQ(got.size(), 10u) << s;
    EXPECT_EQ(std::set<std::size_t>(got.begin(), got.end()).size(), 10u) << s;
    for (const std::size_t i : got) EXPECT_LT(tasks[i], 0) << s;
  }
}

TEST(DemoProposal, RefusesWhatCannotBeProposed) {
  const Blobs b = blobs();
  std::vector<int> tasks(b.n(), -1);
  tasks[0] = 0;
  EXPECT_NE(errorOf([&] {
              propose(b, tasks, "clusters", 36);
            }).find("36 demos asked for, 35 unlabelled (of 36)"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { propose(b, tasks, "clusters", 0); }).find("0 demos asked for"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { propose(b, tasks, "best", 2); }).find("unknown strategy 'best'"),
            std::string::npos);
  EXPECT_NE(
      errorOf([&] { propose(b, std::vector<int>(3, -1), "random", 2); }).find("values for 3 demos"),
      std::string::npos);
}

}  // namespace
}  // namespace ssosil_learning
