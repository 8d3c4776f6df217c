#include "ssosil_learning/model/info_nce.h"

namespace ssosil_learning {

namespace F = torch::nn::functional;

torch::Tensor infoNce(const torch::Tensor& embeddings, const torch::Tensor& labels,
                      double temperature) {
  const int64_t n = embeddings.size(0);
  const auto z = F::normalize(embeddings, F::NormalizeFuncOptions().dim(1));
  const auto s = torch::matmul(z, z.t()) / temperature;  // [N, N]
  const auto l = labels.to(embeddings.device()).view({-1});
  const auto same = l.unsqueeze(0) == l.unsqueeze(1);
  const auto eye = torch::eye(n, torch::TensorOptions().dtype(torch::kBool).device(s.device()));
  const auto positive = same & ~eye;
  const auto negative = ~same;

  // log sum over negatives; a large finite fill (not -inf) keeps gradients finite for
  // anchors without negatives, whose terms then vanish.
  const auto neg_lse = torch::logsumexp(s.masked_fill(~negative, -1e9), 1, /*keepdim=*/true);
  // -log(e^s_ip / (e^s_ip + e^neg_lse)) = softplus(neg_lse - s_ip).
  const auto terms = F::softplus(neg_lse - s) * positive;
  const auto num_pos = positive.sum(1);
  const auto has_pos = num_pos > 0;
  if (!has_pos.any().item<bool>()) return (s * 0).sum();  // keeps the graph
  const auto per_anchor = terms.sum(1) / num_pos.clamp_min(1);
  return per_anchor.masked_select(has_pos).mean();
}

torch::Tensor selfSupervisedInfoNce(const torch::Tensor& view1, const torch::Tensor& view2,
                                    double temperature) {
  const int64_t b = view1.size(0);
  const auto ids = torch::arange(b, torch::TensorOptions().dtype(torch::kLong));
  return infoNce(torch::cat({view1, view2}, 0), torch::cat({ids, ids}, 0), temperature);
}

}  // namespace ssosil_learning
