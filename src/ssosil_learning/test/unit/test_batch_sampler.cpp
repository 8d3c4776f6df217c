#include <gtest/gtest.h>

#include <set>

#include "ssosil_learning/train/batch_sampler.h"
#include "synthetic_data.h"

using namespace ssosil_learning;

TEST(BatchSampler, SameTaskGroupsWithDistinctAnchors) {
  const auto data = testing_data::makeSynthetic({});
  std::vector<std::pair<std::size_t, int>> labelled;
  for (std::size_t e = 0; e < data.tasks.size(); ++e) labelled.emplace_back(e, data.tasks[e]);
  labelled.emplace_back(999, 7);  // a task with one demo: never drawn
  const TaskPairSource source(labelled);
  EXPECT_EQ(source.tasks(), (std::vector<int>{0, 1, 2, 3}));

  const BatchSampler sampler(*data.dataset, 11);
  const PairBatch batch = sampler.samplePairs(source, 10, 2, 3, 0, BatchSampler::LABELLED);
  ASSERT_EQ(batch.pairs.size(), 10u);
  ASSERT_EQ(batch.sample_t.size(), 30u);
  for (std::size_t p = 0; p < batch.pairs.size(); ++p) {
    const auto& pair = batch.pairs[p];
    EXPECT_NE(pair.a, pair.b);
    EXPECT_EQ(data.tasks[pair.a], pair.task);
    EXPECT_EQ(data.tasks[pair.b], pair.task);
    if (p % 2 == 1) {  // groups of 2: the same task, two different conditioning demos
      EXPECT_EQ(batch.pairs[p - 1].task, pair.task);
      EXPECT_NE(batch.pairs[p - 1].a, pair.a);
    }
  }
  for (std::size_t i = 0; i < batch.sample_t.size(); ++i) {
    EXPECT_EQ(batch.sample_episode[i], batch.pairs[batch.sample_pair[i]].b);
    EXPECT_GE(batch.sample_t[i], 0);
    EXPECT_LT(batch.sample_t[i], data.dataset->episode(batch.sample_episode[i]).numSteps());
  }

  // A pure function of (seed, step, stream).
  const PairBatch again = sampler.samplePairs(source, 10, 2, 3, 0, BatchSampler::LABELLED);
  const PairBatch next = sampler.samplePairs(source, 10, 2, 3, 1, BatchSampler::LABELLED);
  EXPECT_EQ(again.sample_t, batch.sample_t);
  EXPECT_EQ(again.sample_episode, batch.sample_episode);
  EXPECT_NE(next.sample_episode, batch.sample_episode);
}

TEST(BatchSampler, DemosAndPseudoPairs) {
  const auto data = testing_data::makeSynthetic({});
  const BatchSampler sampler(*data.dataset, 5);
  const std::vector<std::size_t> pool = {1, 3, 5, 7, 9};
  const auto demos = sampler.sampleDemos(pool, 3, 4);
  EXPECT_EQ(demos.size(), 3u);
  EXPECT_EQ(std::set<std::size_t>(demos.begin(), demos.end()).size(), 3u);
  for (auto d : demos) EXPECT_TRUE(std::count(pool.begin(), pool.end(), d));
  EXPECT_EQ(sampler.sampleDemos(pool, 10, 4).size(), pool.size());

  const PseudoPairSource pseudo({{2, 6}});
  const PairBatch batch = sampler.samplePairs(pseudo, 8, 1, 1, 0, BatchSampler::PSEUDO);
  for (const auto& p : batch.pairs) {
    EXPECT_EQ(p.task, -1);  // pseudo-pairs carry no task
    EXPECT_TRUE((p.a == 2 && p.b == 6) || (p.a == 6 && p.b == 2));
  }
}
