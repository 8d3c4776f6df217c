#include <gtest/gtest.h>

#include <vector>

#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/relabel/pair_selection.h"
#include "ssosil_learning/relabel/pseudo_labels.h"
#include "ssosil_learning/relabel/relabeler.h"
#include "ssosil_learning/util/errors.h"

using namespace ssosil_learning;

namespace {

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

// Two 1-D chains of evenly spaced demos, one labelled demo at the far end of each: task 0 at
// 0, 1, ..., 5 (labelled 0) and task 1 at 7.5, 8.5, ..., 12.5 (labelled 12.5). In a 3-NN
// graph the chains touch at their inner ends (5 and 7.5).
struct Chains {
  std::vector<float> z;
  std::vector<int> tasks;  // -1 unlabelled
  std::vector<int> truth;
  Chains() {
    for (int i = 0; i <= 5; ++i) add(static_cast<float>(i), i == 0 ? 0 : -1, 0);
    for (int i = 0; i <= 5; ++i) add(7.5f + static_cast<float>(i), i == 5 ? 1 : -1, 1);
  }
  void add(float v, int task, int true_task) {
    z.push_back(v);
    tasks.push_back(task);
    truth.push_back(true_task);
  }
};

KnnResult graphOf(const std::vector<float>& z, int k) {
  KnnOptions o;
  o.k = k;
  return nearestNeighbours(z, 1, o);
}

}  // namespace

TEST(PairSelection, NamesAreChecked) {
  for (const char* s : {"knn", "mutual", "propagation", "kmeans", "self"})
    EXPECT_TRUE(isPairSelection(s));
  EXPECT_FALSE(isPairSelection("kNN"));
  EXPECT_FALSE(isPairSelection(""));
  EXPECT_TRUE(selectionUsesLabels("propagation"));
  EXPECT_FALSE(selectionUsesLabels("mutual"));
}

TEST(PairSelection, PropagationSpreadsEachLabelAlongItsChain) {
  const Chains c;
  const PseudoTasks pt = propagateTasks(graphOf(c.z, 3), c.tasks);
  ASSERT_EQ(pt.task.size(), c.z.size());
  for (std::size_t i = 0; i < c.z.size(); ++i) {
    EXPECT_EQ(pt.task[i], c.truth[i]) << "row " << i;
    EXPECT_GT(pt.confidence[i], 0.5f) << "row " << i;
    EXPECT_LE(pt.confidence[i], 1.0f);
  }
  EXPECT_FLOAT_EQ(pt.confidence[0], 1.0f);  // labelled rows keep their task, fully sure
  // Farther from its label along the chain, closer to the other chain: less sure.
  EXPECT_LT(pt.confidence[5], pt.confidence[1]);
}

TEST(PairSelection, PropagationLeavesUnreachedRowsWithoutATask) {
  // Row 2 and 3 form a component of their own (k = 1 graph), no labelled demo in it.
  const std::vector<float> z = {0.0f, 0.1f, 50.0f, 50.1f};
  const PseudoTasks pt = propagateTasks(graphOf(z, 1), {4, -1, -1, -1});
  EXPECT_EQ(pt.task, (std::vector<int>{4, 4, -1, -1}));
  EXPECT_FLOAT_EQ(pt.confidence[2], 0.0f);
  EXPECT_THROW(propagateTasks(graphOf(z, 1), {-1, -1, -1, -1}), DataError);
  EXPECT_THROW(propagateTasks(graphOf(z, 1), {4, -1}), ConfigError);
}

TEST(PairSelection, SeededKMeansKeepsLabelledDemosInTheirTasksCluster) {
  const Chains c;
  PseudoTasks pt = seededKMeans(c.z, 1, c.tasks);
  EXPECT_EQ(pt.task, c.truth);
  EXPECT_LT(pt.confidence[5], pt.confidence[1]);  // nearer the other chain's centroid
  // A labelled demo placed inside the other cluster stays in its own task's cluster.
  const std::vector<float> z = {0.0f, 0.2f, 10.0f, 10.2f, 9.9f};
  const std::vector<int> tasks = {0, -1, 1, -1, 0};
  pt = seededKMeans(z, 1, tasks);
  EXPECT_EQ(pt.task, (std::vector<int>{0, 0, 1, 1, 0}));
  EXPECT_THROW(seededKMeans(z, 2, tasks), ConfigError);
}

// The hand-made set of test_relabeler: 0 (L, task 0), 0.1 (0), 0.25 (0), 5.0 (L, task 1),
// 5.2 (1), 0.45 (1, an outlier near task 0).
// A cluster's labelled demos vote; the smallest task wins a tie; a cluster nobody labelled
// labels nothing; labelled rows keep their own task whatever their cluster votes.
TEST(PairSelection, ClusterTasksAreTheLabelledMajority) {
  //                                 c0: 2 x task 5, 1 x task 1   c1: tie 4/2  c2: none
  const std::vector<int> cluster = {0, 0, 0, 0, 0, 1, 1, 1, 2, 2};
  const std::vector<int> tasks = {5, 5, 1, -1, -1, 4, 2, -1, -1, -1};
  EXPECT_EQ(clusterTasks(cluster, tasks), (std::vector<int>{5, 5, 1, 5, 5, 4, 2, 2, -1, -1}));
  EXPECT_THROW(clusterTasks({0, 1}, {0}), ConfigError);
}

TEST(PairSelection, SelectionsFilterTheKnnPairs) {
  const std::vector<float> z = {0.0f, 0.1f, 0.25f, 5.0f, 5.2f, 0.45f};
  const std::vector<std::size_t> episodes = {10, 11, 12, 13, 14, 15};
  const std::vector<bool> unlabelled = {false, true, true, false, true, true};
  const std::vector<int> row_tasks = {0, -1, -1, 1, -1, -1};
  RelabelRequest req;
  req.out_dir = req.teacher_checkpoint = "unused";
  req.report_ks = {1};
  req.k = 1;

  // kNN in the unlabelled pool: 11->12, 12->11, 14->15, 15->12. Mutual: 15's nearest is 12,
  // 12's is 11, so only (11, 12) and (12, 11) are each other's nearest.
  req.selection = "mutual";
  PseudoPairs pp = makePseudoPairs(z, 1, episodes, unlabelled, req);
  EXPECT_EQ(pp.pairs, (Pairs{{11, 12}, {12, 11}}));
  EXPECT_EQ(pp.covered_queries, 2u);
  EXPECT_TRUE(pp.pseudo_tasks.empty());

  // Pool "training": 11->10 (10's nearest is 11: mutual), 12->11 (11's is 10: no), 14->13
  // (13's is 14: mutual), 15->12 (12's is 11: no).
  req.neighbours = "training";
  pp = makePseudoPairs(z, 1, episodes, unlabelled, req);
  EXPECT_EQ(pp.pairs, (Pairs{{11, 10}, {14, 13}}));
  req.neighbours = "unlabelled";

  // Pseudo-tasks: 15 (0.45) falls to task 0 with its neighbours; 14 is alone in task 1 among
  // the unlabelled pool, so it finds no neighbour of its pseudo-task and gets no pair.
  for (const char* selection : {"propagation", "kmeans"}) {
    req.selection = selection;
    pp = makePseudoPairs(z, 1, episodes, unlabelled, req, row_tasks);
    EXPECT_EQ(pp.pseudo_tasks, (std::vector<int>{0, 0, 0, 1, 1, 0})) << selection;
    EXPECT_EQ(pp.pairs, (Pairs{{11, 12}, {12, 11}, {15, 12}})) << selection;
    EXPECT_EQ(pp.covered_queries, 3u) << selection;
    // Confidence cut: the outlier is the least sure of the unlabelled demos in task 0.
    req.min_confidence = (pp.confidence[5] + std::min(pp.confidence[1], pp.confidence[2])) / 2;
    const PseudoPairs cut = makePseudoPairs(z, 1, episodes, unlabelled, req, row_tasks);
    EXPECT_EQ(cut.pairs, (Pairs{{11, 12}, {12, 11}})) << selection;
    req.min_confidence = 0.0;
    // They need the labelled demos' tasks.
    EXPECT_THROW(makePseudoPairs(z, 1, episodes, unlabelled, req), ConfigError) << selection;
  }

  // "self": every unlabelled demo with itself; the TR scores still come from the search.
  req.selection = "self";
  pp = makePseudoPairs(z, 1, episodes, unlabelled, req);
  EXPECT_EQ(pp.pairs, (Pairs{{11, 11}, {12, 12}, {14, 14}, {15, 15}}));
  EXPECT_EQ(pp.ranks, (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(pp.covered_queries, 4u);
  EXPECT_EQ(pp.search_neighbours[0], 12);

  req.selection = "nearest";
  EXPECT_THROW(makePseudoPairs(z, 1, episodes, unlabelled, req), ConfigError);
  EXPECT_THROW(req.validate(), ConfigError);
  req.selection = "kmeans";
  req.min_confidence = 1.5;
  EXPECT_THROW(req.validate(), ConfigError);
}
