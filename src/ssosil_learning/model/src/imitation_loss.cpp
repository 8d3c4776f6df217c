#include "ssosil_learning/model/imitation_loss.h"

namespace ssosil_learning {

torch::Tensor imitationLoss(const torch::Tensor& output, const torch::Tensor& target,
                            bool discrete) {
  if (discrete) return torch::nn::functional::cross_entropy(output, target.view({-1}));
  return torch::mse_loss(output, target.clamp(-1.0, 1.0));
}

}  // namespace ssosil_learning
