#include "ssosil_learning/model/film_policy.h"

#include <string>

namespace ssosil_learning {

FilmPolicyImpl::FilmPolicyImpl(const FilmPolicyOptions& options) : options_(options) {
  input_ = register_module("input", torch::nn::Linear(options_.feature_dim, options_.hidden));
  for (int b = 0; b < options_.blocks; ++b) {
    layers_.push_back(register_module("block" + std::to_string(b),
                                      torch::nn::Linear(options_.hidden, options_.hidden)));
    films_.push_back(register_module("film" + std::to_string(b),
                                     torch::nn::Linear(options_.z_dim, 2 * options_.hidden)));
  }
  head_ = register_module("head", torch::nn::Linear(options_.hidden, options_.out_dim));
  if (options_.film_zero_init) {
    torch::NoGradGuard no_grad;
    for (auto& film : films_) {
      torch::nn::init::zeros_(film->weight);
      torch::nn::init::zeros_(film->bias);
    }
  }
}

torch::Tensor FilmPolicyImpl::forward(const torch::Tensor& features, const torch::Tensor& z) {
  auto h = torch::gelu(input_->forward(features));
  for (std::size_t b = 0; b < layers_.size(); ++b) {
    const auto gb = films_[b]->forward(z).chunk(2, 1);
    h = h + torch::gelu(layers_[b]->forward(h) * (1 + gb[0]) + gb[1]);
  }
  auto out = head_->forward(h);
  return options_.discrete ? out : torch::tanh(out);
}

}  // namespace ssosil_learning
