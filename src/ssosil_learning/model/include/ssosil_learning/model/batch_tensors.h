#pragma once

#include <torch/torch.h>

#include <cstddef>
#include <random>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/model/augment.h"
#include "ssosil_learning/model/one_shot_model.h"

namespace ssosil_learning {

// Turns planned batches (episode indices, timesteps) into CPU tensors the model takes.
// Which frames make a demo's tokens depends on the demo encoder:
//   final_frame:   [last frame]
//   transformer:   every frame (evenly subsampled to max_demo_frames)
//   compositional: segment 1 = frames 0 .. first status-bar change (subsampled),
//                  segment 2 = [last frame with the status bar blanked]
// Every token is the stack of frame_stack frames ending at it, as the policy sees states.
class TensorBuilder {
 public:
  TensorBuilder(const FrameStore& store, const ModelConfig& model);

  // [N, 3 * frame_stack, S, S] float in [0, 1]: the stacks ending at (episodes[i], t[i]).
  torch::Tensor states(const std::vector<std::size_t>& episodes, const std::vector<int>& t) const;
  // Continuous: [N, action_dim] float; discrete: [N] long class indices.
  torch::Tensor actions(const std::vector<std::size_t>& episodes, const std::vector<int>& t) const;
  // Demo tokens; with an augmenter, one draw per demo applied to all its frames.
  DemoInput demos(const std::vector<std::size_t>& episodes, const Augmenter* augmenter = nullptr,
                  std::mt19937* rng = nullptr) const;
  // Token frame indices of one episode, per segment.
  std::vector<std::vector<int>> tokenFrames(std::size_t episode) const;

  const FrameStore& store() const { return store_; }

 private:
  struct Token {
    std::size_t episode;
    int t;
    bool blank;
    int demo;  // index into the batch, for the augmentation draw
  };
  torch::Tensor gather(const std::vector<Token>& tokens, const std::vector<AugmentParams>* params,
                       const Augmenter* augmenter) const;

  const FrameStore& store_;
  ModelConfig model_;
  int blank_rows_ = 0;
  std::vector<int> first_press_;  // per episode (compositional only)
};

// Concatenation along the batch (segment by segment) and device moves of demo inputs.
DemoInput concatDemoInputs(const std::vector<DemoInput>& inputs);
DemoInput demoInputTo(const DemoInput& input, const torch::Device& device);
// Demos [begin, end) of `input`.
DemoInput sliceDemoInput(const DemoInput& input, int64_t begin, int64_t end);

// z of dataset episodes in chunks, row-major [N x E], under eval() and NoGradGuard; the
// model's train/eval mode is restored afterwards.
std::vector<float> embedEpisodes(OneShotModel& model, const TensorBuilder& builder,
                                 const std::vector<std::size_t>& episodes,
                                 const torch::Device& device, int chunk = 128);

// Evenly spaced indices 0 .. count-1 (first and last included), at most `max` (0 = all).
std::vector<int> evenlySpaced(int count, int max);

}  // namespace ssosil_learning
