#include "ssosil_learning/train/batch_sampler.h"

#include <algorithm>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

TaskPairSource::TaskPairSource(const std::vector<std::pair<std::size_t, int>>& labelled) {
  std::map<int, std::vector<std::size_t>> by_task;
  for (const auto& [episode, task] : labelled) by_task[task].push_back(episode);
  for (auto& [task, demos] : by_task) {
    if (demos.size() < 2) continue;  // no pair possible
    tasks_.push_back(task);
    demos_[task] = std::move(demos);
  }
}

DemoPair TaskPairSource::sample(std::mt19937& rng) const {
  if (tasks_.empty()) throw DataError("no task has two labelled demos: no pair to draw");
  const int task = tasks_[std::uniform_int_distribution<std::size_t>(0, tasks_.size() - 1)(rng)];
  const auto& demos = demos_.at(task);
  std::uniform_int_distribution<std::size_t> pick(0, demos.size() - 1);
  const std::size_t i = pick(rng);
  std::size_t j = std::uniform_int_distribution<std::size_t>(0, demos.size() - 2)(rng);
  if (j >= i) ++j;  // distinct from i, uniform over the rest
  return {demos[i], demos[j], task};
}

std::vector<DemoPair> PairSource::sampleGroup(std::mt19937& rng, int size) const {
  std::vector<DemoPair> out;
  for (int i = 0; i < size; ++i) out.push_back(sample(rng));
  return out;
}

std::vector<DemoPair> TaskPairSource::sampleGroup(std::mt19937& rng, int size) const {
  if (tasks_.empty()) throw DataError("no task has two labelled demos: no pair to draw");
  const int task = tasks_[std::uniform_int_distribution<std::size_t>(0, tasks_.size() - 1)(rng)];
  std::vector<std::size_t> demos = demos_.at(task);
  std::vector<DemoPair> out;
  for (int i = 0; i < size; ++i) {
    // a: without replacement while the task has unused demos (partial Fisher-Yates).
    const std::size_t k = static_cast<std::size_t>(i) % demos.size();
    if (k == 0 && i > 0) std::shuffle(demos.begin(), demos.end(), rng);
    const std::size_t j = std::uniform_int_distribution<std::size_t>(k, demos.size() - 1)(rng);
    std::swap(demos[k], demos[j]);
    const std::size_t a = demos[k];
    // b: any other demo of the task.
    std::size_t b;
    do {
      b = demos[std::uniform_int_distribution<std::size_t>(0, demos.size() - 1)(rng)];
    } while (b == a);
    out.push_back({a, b, task});
  }
  return out;
}

PseudoPairSource::PseudoPairSource(std::vector<std::pair<std::size_t, std::size_t>> pairs)
    : pairs_(std::move(pairs)) {}

DemoPair PseudoPairSource::sample(std::mt19937& rng) const {
  if (pairs_.empty()) throw DataError("no pseudo-pairs to draw");
  const auto& p = pairs_[std::uniform_int_distribution<std::size_t>(0, pairs_.size() - 1)(rng)];
  const bool swap = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
  return {swap ? p.second : p.first, swap ? p.first : p.second, -1};
}

BatchSampler::BatchSampler(const DemoDataset& dataset, std::uint32_t seed)
    : dataset_(dataset), seed_(seed) {}

std::mt19937 BatchSampler::generator(std::uint64_t step, Stream stream) const {
  std::seed_seq seq{seed_, static_cast<std::uint32_t>(step & 0xffffffffu),
                    static_cast<std::uint32_t>(step >> 32), static_cast<std::uint32_t>(stream)};
  return std::mt19937(seq);
}

PairBatch BatchSampler::samplePairs(const PairSource& source, int num_pairs, int group_size,
                                    int samples_per_pair, std::uint64_t step, Stream stream) const {
  auto rng = generator(step, stream);
  PairBatch batch;
  while (static_cast<int>(batch.pairs.size()) < num_pairs) {
    const int n =
        std::min(std::max(group_size, 1), num_pairs - static_cast<int>(batch.pairs.size()));
    const auto group =
        n == 1 ? std::vector<DemoPair>{source.sample(rng)} : source.sampleGroup(rng, n);
    batch.pairs.insert(batch.pairs.end(), group.begin(), group.end());
  }
  for (std::size_t p = 0; p < batch.pairs.size(); ++p) {
    const std::size_t b = batch.pairs[p].b;
    const int steps = dataset_.episode(b).numSteps();
    if (steps < 1) throw DataError("demo " + dataset_.episode(b).file + " has no actions");
    std::uniform_int_distribution<int> pick_t(0, steps - 1);
    for (int s = 0; s < samples_per_pair; ++s) {
      batch.sample_pair.push_back(p);
      batch.sample_episode.push_back(b);
      batch.sample_t.push_back(pick_t(rng));
    }
  }
  return batch;
}

std::vector<std::size_t> BatchSampler::sampleDemos(const std::vector<std::size_t>& pool, int n,
                                                   std::uint64_t step) const {
  auto rng = generator(step, SELF_SUPERVISED);
  std::vector<std::size_t> picked = pool;
  const std::size_t k = std::min(picked.size(), static_cast<std::size_t>(std::max(n, 0)));
  // Partial Fisher-Yates: the first k are a uniform sample without replacement.
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = std::uniform_int_distribution<std::size_t>(i, picked.size() - 1)(rng);
    std::swap(picked[i], picked[j]);
  }
  picked.resize(k);
  return picked;
}

}  // namespace ssosil_learning
