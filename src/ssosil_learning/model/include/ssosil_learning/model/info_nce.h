#pragma once

#include <torch/torch.h>

namespace ssosil_learning {

// Supervised InfoNCE over a batch of embeddings [N, D] with integer labels [N] (task ids or,
// for the self-supervised loss, demo ids). Similarities are cosine / temperature:
//   s_ij = <z_i, z_j> / (|z_i| |z_j| tau).
// For every anchor i and every positive p (p != i, same label):
//   l_ip = -log( exp(s_ip) / (exp(s_ip) + sum_{n: label_n != label_i} exp(s_in)) ),
// so other same-label items are never negatives. The loss is the mean over anchors that
// have a positive of the mean of l_ip over their positives; 0 if no anchor has one.
torch::Tensor infoNce(const torch::Tensor& embeddings, const torch::Tensor& labels,
                      double temperature);

// Self-supervised InfoNCE (NT-Xent) between two views [B, D] of the same B demos: the
// positive of view1[i] is view2[i] and vice versa; the other 2B - 2 items are negatives.
torch::Tensor selfSupervisedInfoNce(const torch::Tensor& view1, const torch::Tensor& view2,
                                    double temperature);

}  // namespace ssosil_learning
