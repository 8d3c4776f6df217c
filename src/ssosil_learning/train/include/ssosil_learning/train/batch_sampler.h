#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <utility>
#include <vector>

namespace ssosil_learning {

class DemoDataset;

// A conditioning pair: the policy imitates demo b while conditioned on z(a).
struct DemoPair {
  std::size_t a = 0;
  std::size_t b = 0;
  int task = -1;  // shared task for labelled pairs; -1 for pseudo-pairs (no task known)
};

// Where pairs come from. The teacher draws labelled same-task pairs; the student also
// draws kNN pseudo-pairs. Both go through the same BatchSampler.
class PairSource {
 public:
  virtual ~PairSource() = default;
  virtual DemoPair sample(std::mt19937& rng) const = 0;
  // `size` pairs that belong together (the same task, distinct a's where the source knows
  // tasks); by default independent draws.
  virtual std::vector<DemoPair> sampleGroup(std::mt19937& rng, int size) const;
  virtual bool empty() const = 0;
};

// Same-task pairs (a != b) from labelled demos: a task uniformly among tasks with at least
// two demos, then two distinct demos of it. A group is `size` pairs of one task whose a's
// are distinct demos (as many as the task has), so the a's are InfoNCE positives of each
// other and the batch needs no second embedding pass over the b's.
class TaskPairSource : public PairSource {
 public:
  // (episode index, task id) of every labelled training demo.
  explicit TaskPairSource(const std::vector<std::pair<std::size_t, int>>& labelled);
  DemoPair sample(std::mt19937& rng) const override;
  std::vector<DemoPair> sampleGroup(std::mt19937& rng, int size) const override;
  bool empty() const override { return tasks_.empty(); }
  const std::vector<int>& tasks() const { return tasks_; }

 private:
  std::vector<int> tasks_;
  std::map<int, std::vector<std::size_t>> demos_;
};

// Pseudo-pairs (a, b), e.g. every unlabelled demo with each of its k nearest neighbours;
// drawn uniformly, in a random order (a, b) or (b, a).
class PseudoPairSource : public PairSource {
 public:
  explicit PseudoPairSource(std::vector<std::pair<std::size_t, std::size_t>> pairs);
  DemoPair sample(std::mt19937& rng) const override;
  bool empty() const override { return pairs_.empty(); }
  std::size_t size() const { return pairs_.size(); }

 private:
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
};

// B pairs plus the imitation samples drawn from their b demos.
struct PairBatch {
  std::vector<DemoPair> pairs;
  std::vector<std::size_t> sample_pair;     // pair index of each sample
  std::vector<std::size_t> sample_episode;  // = pairs[sample_pair[i]].b
  std::vector<int> sample_t;                // timestep in [0, numSteps)
};

// Seeded batch planning, torch-free. Each draw is a pure function of (seed, step, stream):
// a resumed run draws exactly the batches the uninterrupted run would have drawn.
class BatchSampler {
 public:
  enum Stream : std::uint32_t {
    LABELLED = 0,
    SELF_SUPERVISED = 1,
    PSEUDO = 2,
    AUGMENT = 3,
    LABELLED_AUGMENT = 4,
    HUE = 5,
    PSEUDO_HUE = 6
  };

  BatchSampler(const DemoDataset& dataset, std::uint32_t seed);

  // num_pairs pairs in groups of group_size (see PairSource::sampleGroup), each with
  // samples_per_pair imitation timesteps of its b.
  PairBatch samplePairs(const PairSource& source, int num_pairs, int group_size,
                        int samples_per_pair, std::uint64_t step, Stream stream) const;
  // n distinct demos of `pool` (all of it, shuffled, if n exceeds it).
  std::vector<std::size_t> sampleDemos(const std::vector<std::size_t>& pool, int n,
                                       std::uint64_t step) const;
  // The generator for (step, stream), e.g. for augmentation draws.
  std::mt19937 generator(std::uint64_t step, Stream stream) const;

 private:
  const DemoDataset& dataset_;
  std::uint32_t seed_;
};

}  // namespace ssosil_learning
