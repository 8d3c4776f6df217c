#pragma once

#include <torch/torch.h>

namespace ssosil_learning {

// Behaviour cloning loss. Continuous: mean squared error between the policy's tanh output
// [N, A] and the demo's actions [N, A] clipped to [-1, 1] (the policy cannot leave that
// range). Discrete: cross-entropy of logits [N, C] against class indices [N] (long).
torch::Tensor imitationLoss(const torch::Tensor& output, const torch::Tensor& target,
                            bool discrete);

}  // namespace ssosil_learning
