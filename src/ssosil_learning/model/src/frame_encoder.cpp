#include "ssosil_learning/model/frame_encoder.h"

#include <ATen/autocast_mode.h>

#include <string>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

FrameEncoderImpl::FrameEncoderImpl(const FrameEncoderOptions& options) : options_(options) {
  if (options_.channels.size() != options_.strides.size() ||
      options_.channels.size() < static_cast<std::size_t>(NUM_FILM_LAYERS))
    throw ConfigError("model.conv_channels / model.conv_strides: need matching sizes >= 3");
  int in = options_.in_channels;
  int side = options_.image_size;
  const int first_film = static_cast<int>(options_.channels.size()) - NUM_FILM_LAYERS;
  for (std::size_t i = 0; i < options_.channels.size(); ++i) {
    const int out = options_.channels[i];
    const int stride = options_.strides[i];
    convs_.push_back(register_module(
        "conv" + std::to_string(i),
        torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).stride(stride).padding(1))));
    if (options_.film_dim > 0 && static_cast<int>(i) >= first_film)
      films_.push_back(register_module("film" + std::to_string(i),
                                       torch::nn::Linear(options_.film_dim, 2 * out)));
    side = (side + 2 - 3) / stride + 1;
    in = out;
  }
  fc_ = register_module("fc", torch::nn::Linear(in * side * side, options_.feature_dim));

  // He initialisation (ReLU gain): torch's default init shrinks the signal at every layer,
  // and on real frames (a uniform floor with small objects) five layers left every frame
  // with almost the same feature, z collapsed to one point and no loss could move it.
  torch::NoGradGuard no_grad;
  for (auto& conv : convs_) {
    torch::nn::init::kaiming_normal_(conv->weight, 0.0, torch::kFanIn, torch::kReLU);
    torch::nn::init::zeros_(conv->bias);
  }
  torch::nn::init::kaiming_normal_(fc_->weight, 0.0, torch::kFanIn, torch::kReLU);
  torch::nn::init::zeros_(fc_->bias);
  if (options_.film_zero_init)
    for (auto& film : films_) {
      torch::nn::init::zeros_(film->weight);
      torch::nn::init::zeros_(film->bias);
    }
}

void FrameEncoderImpl::ensureChannelsLast() {
  // Channels-last (NHWC) convolutions run 1.5-2x faster in Debian's libtorch 1.13 (oneDNN)
  // on this CPU, weights included. Checked on every call because loading a checkpoint or
  // moving the module restores the default layout.
  torch::NoGradGuard no_grad;
  for (auto& conv : convs_)
    if (!conv->weight.is_contiguous(torch::MemoryFormat::ChannelsLast))
      conv->weight.set_data(conv->weight.contiguous(torch::MemoryFormat::ChannelsLast));
}

torch::Tensor FrameEncoderImpl::forward(const torch::Tensor& x, const torch::Tensor& z) {
  ensureChannelsLast();
  const bool modulate = z.defined() && !films_.empty();
  const int first_film = static_cast<int>(convs_.size()) - NUM_FILM_LAYERS;
  // Centred pixels: a mid-grey floor would otherwise be a large constant in every feature.
  const double scale = options_.input_scale;
  torch::Tensor h = scale != 1.0 ? (x * scale).sub_(0.5 * scale) : x - 0.5;
  // One copy to the first convolution's layout and, under bf16 autocast, its dtype: the
  // convolution would otherwise cast a channels-last fp32 copy again (a third of a bf16
  // pointmass step went to copies of the input).
  const auto dtype =
      at::autocast::is_cpu_enabled() ? at::autocast::get_autocast_cpu_dtype() : h.scalar_type();
  h = h.to(dtype, /*non_blocking=*/false, /*copy=*/false, torch::MemoryFormat::ChannelsLast);
  for (std::size_t i = 0; i < convs_.size(); ++i) {
    h = convs_[i]->forward(h);
    if (modulate && static_cast<int>(i) >= first_film) {
      const auto gb = films_[i - first_film]->forward(z).chunk(2, 1);
      h = h * (1 + gb[0].unsqueeze(-1).unsqueeze(-1)) + gb[1].unsqueeze(-1).unsqueeze(-1);
    }
    h = torch::relu(h);
  }
  return torch::relu(fc_->forward(h.flatten(1)));
}

}  // namespace ssosil_learning
