#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"

namespace ssosil_learning {

// Frame features of a batch of demos, packed: the valid tokens of demo 0, then demo 1, ...
struct TokenSequence {
  torch::Tensor features;        // [sum(lengths), F]
  std::vector<int64_t> lengths;  // tokens per demo, each >= 1
};

// Demo -> z (unit length, embedding_dim), from per-frame CNN features:
// - "final_frame": linear map of the last token (the demo's final frame); one segment.
// - "transformer": bidirectional transformer over [class token, frame tokens] with
//   sinusoidal positions and a padding mask, z from the class token; one segment.
// - "compositional": two segments (frames up to the first pad press; the final frame with
//   the status bar blanked) through the same transformer, each with its own class token
//   and head: z = [z1, z2] / sqrt(2). Lets unseen pad pairs be composed from seen halves.
class DemoEncoderImpl : public torch::nn::Module {
 public:
  DemoEncoderImpl(const ModelConfig& config, int feature_dim);

  torch::Tensor forward(const std::vector<TokenSequence>& segments);

  int embeddingDim() const { return embedding_dim_; }

 private:
  torch::Tensor encodeSequence(const TokenSequence& tokens, int segment);

  bool use_transformer_ = false;
  int num_segments_ = 1;
  int embedding_dim_ = 0;
  int d_model_ = 0;
  torch::nn::Linear final_head_{nullptr};
  torch::nn::Linear in_proj_{nullptr};
  torch::Tensor cls_;  // [num_segments, d_model]
  torch::nn::TransformerEncoder transformer_{nullptr};
  torch::nn::LayerNorm norm_{nullptr};
  std::vector<torch::nn::Linear> heads_;
};
TORCH_MODULE(DemoEncoder);

// Sinusoidal position code [length, d].
torch::Tensor sinusoidalPositions(int64_t length, int64_t d);

}  // namespace ssosil_learning
