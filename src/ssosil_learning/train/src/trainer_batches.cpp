// The demos of one step: labelled pairs, pseudo-pairs and self-supervised views.
#include "trainer_impl.h"

#include <torch/torch.h>

#include <map>

#include "ssosil_learning/model/batch_tensors.h"
#include "ssosil_learning/model/hue_rotation.h"
#include "ssosil_learning/train/batch_sampler.h"

namespace ssosil_learning {

namespace {

// Every token row of demo i rotated by angles[i] (segment by segment).
void rotateDemoHue(DemoInput& demos, const std::vector<float>& angles) {
  for (auto& seg : demos.segments) {
    const auto per_demo = torch::tensor(angles, torch::kFloat);
    const auto rows = torch::repeat_interleave(per_demo, torch::tensor(seg.lengths, torch::kLong));
    seg.frames = rotateHue(seg.frames, rows);
  }
}

}  // namespace

// Every demo of this step goes through one embedding pass: fewer, larger convolutions are
// faster on this CPU than several small ones. Labelled pairs come in same-task groups, so
// the z(a) of a group are each other's InfoNCE positives and the b's need no embedding.
Trainer::Impl::StepBatch Trainer::Impl::sampleBatch(std::int64_t s, bool pseudo, bool ssl,
                                                    bool oracle) {
  const OptimConfig& O = cfg.optim;
  StepBatch b;
  std::int64_t z_rows = 0;
  {  // labelled pairs: imitation and InfoNCE
    b.lab = sampler->samplePairs(*task_pairs, O.batch_size, O.pairs_per_task, O.samples_per_pair, s,
                                 BatchSampler::LABELLED);
    std::vector<std::size_t> eps;
    for (const auto& p : b.lab.pairs) eps.push_back(p.a);
    if (!oracle) {
      if (cfg.loss.augment_labelled) {
        auto rng = sampler->generator(s, BatchSampler::LABELLED_AUGMENT);
        b.parts.push_back(builder->demos(eps, augmenter.get(), &rng));
      } else {
        b.parts.push_back(builder->demos(eps));
      }
      if (cfg.loss.hue_rotation > 0) {
        // One angle per task of the step: a task's pairs are each other's InfoNCE
        // positives, so they must keep one colour.
        std::map<int, std::size_t> group_of;  // task -> its angle, in order of appearance
        for (const auto& p : b.lab.pairs) group_of.emplace(p.task, group_of.size());
        auto rng = sampler->generator(s, BatchSampler::HUE);
        const auto angles = drawHueAngles(group_of.size(), cfg.loss.hue_rotation, rng);
        for (const auto& p : b.lab.pairs) b.lab_hue.push_back(angles[group_of.at(p.task)]);
        rotateDemoHue(b.parts.back(), b.lab_hue);
      }
    }
    z_rows += static_cast<std::int64_t>(eps.size());
  }
  if (pseudo) {
    b.pse = sampler->samplePairs(*pseudo_pairs, O.pseudo_batch_size, 1, O.samples_per_pair, s,
                                 BatchSampler::PSEUDO);
    std::vector<std::size_t> eps;
    for (const auto& p : b.pse.pairs) eps.push_back(p.a);
    b.parts.push_back(builder->demos(eps));
    if (cfg.loss.hue_rotation > 0) {
      auto rng = sampler->generator(s, BatchSampler::PSEUDO_HUE);
      b.pse_hue = drawHueAngles(b.pse.pairs.size(), cfg.loss.hue_rotation, rng);
      rotateDemoHue(b.parts.back(), b.pse_hue);
    }
    b.pse_z0 = z_rows;
    z_rows += static_cast<std::int64_t>(eps.size());
  }
  if (ssl) {
    const auto demos = sampler->sampleDemos(training, O.ssl_batch_size, s);
    auto rng = sampler->generator(s, BatchSampler::AUGMENT);
    b.parts.push_back(builder->demos(demos, augmenter.get(), &rng));
    b.parts.push_back(builder->demos(demos, augmenter.get(), &rng));
    b.ssl_z0 = z_rows;
    b.ssl_n = static_cast<std::int64_t>(demos.size());
  }
  return b;
}

}  // namespace ssosil_learning
