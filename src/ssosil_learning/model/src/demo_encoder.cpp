#include "ssosil_learning/model/demo_encoder.h"

#include <cmath>
#include <string>

#include "autocast_scope.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace F = torch::nn::functional;

torch::Tensor sinusoidalPositions(int64_t length, int64_t d) {
  auto pos = torch::arange(length, torch::kFloat).unsqueeze(1);
  auto i = torch::arange(d, torch::kFloat).unsqueeze(0);
  auto angle = pos * torch::exp(-std::log(10000.0) * (2 * torch::floor(i / 2)) / d);
  auto even = (torch::arange(d) % 2 == 0).unsqueeze(0);
  return torch::where(even, torch::sin(angle), torch::cos(angle));
}

DemoEncoderImpl::DemoEncoderImpl(const ModelConfig& config, int feature_dim)
    : embedding_dim_(config.embedding_dim), d_model_(config.d_model) {
  if (config.demo_encoder == "final_frame") {
    final_head_ = register_module("final_head", torch::nn::Linear(feature_dim, embedding_dim_));
    return;
  }
  if (config.demo_encoder != "transformer" && config.demo_encoder != "compositional")
    throw ConfigError("model.demo_encoder: unknown kind '" + config.demo_encoder + "'");
  use_transformer_ = true;
  num_segments_ = config.demo_encoder == "compositional" ? 2 : 1;
  in_proj_ = register_module("in_proj", torch::nn::Linear(feature_dim, d_model_));
  cls_ = register_parameter("cls", torch::randn({num_segments_, d_model_}) * 0.02);
  torch::nn::TransformerEncoderLayerOptions layer(d_model_, config.transformer_heads);
  layer.dim_feedforward(2 * d_model_).dropout(0.0);
  transformer_ = register_module(
      "transformer", torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(
                         torch::nn::TransformerEncoderLayer(layer), config.transformer_layers)));
  norm_ = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d_model_})));
  for (int s = 0; s < num_segments_; ++s)
    heads_.push_back(register_module("head" + std::to_string(s),
                                     torch::nn::Linear(d_model_, embedding_dim_ / num_segments_)));
}

torch::Tensor DemoEncoderImpl::encodeSequence(const TokenSequence& tokens, int segment) {
  const int64_t batch = static_cast<int64_t>(tokens.lengths.size());
  const auto device = tokens.features.device();
  auto x = in_proj_->forward(tokens.features);  // [M, d]
  auto pieces = torch::split_with_sizes(x, tokens.lengths, 0);
  auto padded = torch::nn::utils::rnn::pad_sequence(pieces, /*batch_first=*/false);  // [T,B,d]
  const int64_t t_max = padded.size(0);
  padded = padded + sinusoidalPositions(t_max, d_model_).to(device).unsqueeze(1);
  auto cls = cls_[segment].view({1, 1, d_model_}).expand({1, batch, d_model_});
  auto seq = torch::cat({cls, padded}, 0);  // [T+1, B, d]

  // True where a position is padding; the class token (position 0) is always valid.
  auto lengths = torch::tensor(tokens.lengths, torch::kLong).to(device);
  auto positions =
      torch::arange(t_max + 1, torch::TensorOptions().dtype(torch::kLong).device(device));
  auto pad_mask = positions.unsqueeze(0) > lengths.unsqueeze(1);  // [B, T+1]
  // The attention in fp32: libtorch 1.13's masks it with masked_fill, which has no bf16
  // kernel on the CPU (and its few tokens cost little next to the CNN).
  const AutocastScope fp32(false);
  auto out = transformer_->forward(seq.to(torch::kFloat), /*src_mask=*/torch::Tensor(), pad_mask);
  return heads_[segment]->forward(norm_->forward(out[0]));
}

torch::Tensor DemoEncoderImpl::forward(const std::vector<TokenSequence>& segments) {
  if (static_cast<int>(segments.size()) != num_segments_)
    throw LearningError("demo encoder: expected " + std::to_string(num_segments_) +
                        " segment(s), got " + std::to_string(segments.size()));
  // z is normalised in fp32 also when the layers ran in bf16 (8 bits of mantissa would put
  // ~1e-2 of noise on InfoNCE's logits at temperature 0.1).
  const auto unit = F::NormalizeFuncOptions().dim(1);
  const auto unitOf = [&unit](const torch::Tensor& x) {
    return F::normalize(x.to(torch::kFloat), unit);
  };
  if (!use_transformer_) {
    const auto& tokens = segments[0];
    std::vector<int64_t> last;
    int64_t offset = 0;
    for (int64_t n : tokens.lengths) {
      offset += n;
      last.push_back(offset - 1);
    }
    auto idx = torch::tensor(last, torch::kLong).to(tokens.features.device());
    return unitOf(final_head_->forward(tokens.features.index_select(0, idx)));
  }
  if (num_segments_ == 1) return unitOf(encodeSequence(segments[0], 0));
  std::vector<torch::Tensor> parts;
  for (int s = 0; s < num_segments_; ++s) parts.push_back(unitOf(encodeSequence(segments[s], s)));
  return torch::cat(parts, 1) / std::sqrt(static_cast<double>(num_segments_));
}

}  // namespace ssosil_learning
