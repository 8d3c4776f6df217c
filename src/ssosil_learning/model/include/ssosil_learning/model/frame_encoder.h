#pragma once

#include <torch/torch.h>

#include <vector>

namespace ssosil_learning {

struct FrameEncoderOptions {
  int in_channels = 6;  // 3 x frame_stack
  int image_size = 64;
  std::vector<int> channels = {32, 64, 64, 128, 128};
  std::vector<int> strides = {2, 2, 2, 1, 1};
  int feature_dim = 128;
  int film_dim = 0;  // > 0: the last 3 conv layers can be FiLM-modulated by a z of this size
  double input_scale = 1.0;     // centred pixels (x - 0.5) are multiplied by this
  bool film_zero_init = false;  // FiLM layers start at the identity
};

// 5-layer CNN (3x3 convs, ReLU), flatten, linear, ReLU. Shared by the policy's state pass
// and the demo encoder's pass. With a z, the last 3 conv layers are modulated as
// h * (1 + gamma(z)) + beta(z) before their ReLU; without one (the embedding pass), the same
// weights run unmodulated. FiLM inside the CNN made pointmass conditioning bite much sooner
// (results/REPORT.md).
class FrameEncoderImpl : public torch::nn::Module {
 public:
  explicit FrameEncoderImpl(const FrameEncoderOptions& options);

  // x: [N, in_channels, S, S] in [0, 1]; z: [N, film_dim] or undefined. Returns [N, feature].
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& z = torch::Tensor());

  static constexpr int NUM_FILM_LAYERS = 3;

 private:
  void ensureChannelsLast();

  FrameEncoderOptions options_;
  std::vector<torch::nn::Conv2d> convs_;
  std::vector<torch::nn::Linear> films_;  // one per modulated layer: z -> [gamma, beta]
  torch::nn::Linear fc_{nullptr};
};
TORCH_MODULE(FrameEncoder);

}  // namespace ssosil_learning
