#pragma once

#include <torch/torch.h>

#include <vector>

namespace ssosil_learning {

struct FilmPolicyOptions {
  int feature_dim = 128;  // frame feature of the state
  int z_dim = 64;
  int hidden = 128;
  int blocks = 3;
  int out_dim = 2;  // continuous: action_dim; discrete: number of classes
  bool discrete = false;
  bool film_zero_init = false;  // FiLM layers start at the identity (gamma = beta = 0)
};

// MLP policy conditioned on z: an input layer, then `blocks` residual FiLM blocks
// h += GELU(W h * (1 + gamma(z)) + beta(z)), then a head. Continuous head: tanh, so actions
// stay in [-1, 1]; discrete head: logits for cross-entropy.
class FilmPolicyImpl : public torch::nn::Module {
 public:
  explicit FilmPolicyImpl(const FilmPolicyOptions& options);

  // features: [N, feature_dim]; z: [N, z_dim]. Returns [N, out_dim].
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& z);

  bool discrete() const { return options_.discrete; }

 private:
  FilmPolicyOptions options_;
  torch::nn::Linear input_{nullptr};
  std::vector<torch::nn::Linear> layers_;
  std::vector<torch::nn::Linear> films_;
  torch::nn::Linear head_{nullptr};
};
TORCH_MODULE(FilmPolicy);

}  // namespace ssosil_learning
