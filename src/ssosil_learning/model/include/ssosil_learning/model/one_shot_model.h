#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/model/demo_encoder.h"
#include "ssosil_learning/model/film_policy.h"
#include "ssosil_learning/model/frame_encoder.h"
#include "ssosil_learning/model/model_io.h"
#include "ssosil_learning/model/precision.h"

namespace ssosil_learning {

// One segment of a batch of demos: stacked frames of every token of every demo, packed.
struct DemoFrames {
  torch::Tensor frames;  // [sum(lengths), 3 * frame_stack, S, S], float in [0, 1], any layout
  std::vector<int64_t> lengths;  // tokens per demo
};
struct DemoInput {
  std::vector<DemoFrames> segments;  // 1, or 2 for the compositional encoder
  int64_t batchSize() const {
    return segments.empty() ? 0 : static_cast<int64_t>(segments[0].lengths.size());
  }
};

// Frame encoder (shared by both passes) + demo encoder + FiLM policy + the one-layer
// projection head of the self-supervised loss. Every pass returns fp32; with Precision::Bf16
// its convolutions and linear layers run in bf16 (torch's CPU autocast), the demo encoder's
// attention in fp32.
class OneShotModelImpl : public torch::nn::Module {
 public:
  OneShotModelImpl(const ModelConfig& config, const ModelIo& io);

  // Demo -> z, [B, embedding_dim], unit length. The CNN runs unmodulated here.
  torch::Tensor embed(const DemoInput& demos);
  // Oracle only (conditioning "task"): task ids [B] (long) -> z, [B, embedding_dim], unit
  // length like a demo's z.
  torch::Tensor embedTasks(const torch::Tensor& task_ids);
  // States [N, 3 * frame_stack, S, S] and their demos' z [N, E] -> action output [N, out]:
  // tanh-squashed actions (continuous) or logits (discrete).
  torch::Tensor act(const torch::Tensor& states, const torch::Tensor& z);
  // Self-supervised projection head g(z).
  torch::Tensor project(const torch::Tensor& z);

  const ModelConfig& config() const { return config_; }
  const ModelIo& io() const { return io_; }
  // Not part of the architecture: a checkpoint trained in one precision runs in the other.
  void setPrecision(Precision precision) { precision_ = precision; }
  Precision precision() const { return precision_; }

 private:
  ModelConfig config_;
  ModelIo io_;
  Precision precision_ = Precision::Fp32;
  FrameEncoder frames_{nullptr};
  FrameEncoder demo_frames_{nullptr};  // the demo encoder's own CNN, unless shared
  DemoEncoder demo_{nullptr};
  FilmPolicy policy_{nullptr};
  torch::nn::Linear projection_{nullptr};
  torch::nn::Embedding task_embedding_{nullptr};
};
TORCH_MODULE(OneShotModel);

// Frame stacking: [T, C, H, W] frames of one episode -> [T, C * k, H, W], where row t holds
// frames t-k+1 .. t (oldest first) and frame 0 repeats before the start.
torch::Tensor stackFrames(const torch::Tensor& episode_frames, int k);

// Index of frame `t - k + 1 + i` for stack slot i, clamped at frame 0.
inline int stackedFrameIndex(int t, int k, int i) {
  const int s = t - k + 1 + i;
  return s < 0 ? 0 : s;
}

}  // namespace ssosil_learning
