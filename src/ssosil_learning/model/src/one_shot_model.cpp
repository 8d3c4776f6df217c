#include "ssosil_learning/model/one_shot_model.h"

#include <cmath>

#include "autocast_scope.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

torch::Tensor toFloat(const torch::Tensor& t) {
  return t.scalar_type() == torch::kFloat ? t : t.to(torch::kFloat);
}

}  // namespace

OneShotModelImpl::OneShotModelImpl(const ModelConfig& config, const ModelIo& io)
    : config_(config), io_(io) {
  config_.validate();
  FrameEncoderOptions fo;
  fo.in_channels = 3 * config_.frame_stack;
  fo.image_size = io_.image_size;
  fo.channels = config_.conv_channels;
  fo.strides = config_.conv_strides;
  fo.feature_dim = config_.feature_dim;
  fo.film_dim = config_.conv_film ? config_.embedding_dim : 0;
  fo.input_scale = config_.input_scale;
  fo.film_zero_init = config_.film_zero_init;
  frames_ = register_module("frame_encoder", FrameEncoder(fo));
  if (!config_.shared_frame_encoder) {
    FrameEncoderOptions demo_fo = fo;
    demo_fo.film_dim = 0;  // the embedding pass is never modulated
    demo_frames_ = register_module("demo_frame_encoder", FrameEncoder(demo_fo));
  }
  demo_ = register_module("demo_encoder", DemoEncoder(config_, config_.feature_dim));

  FilmPolicyOptions po;
  po.feature_dim = config_.feature_dim;
  po.z_dim = config_.embedding_dim;
  po.hidden = config_.hidden;
  po.blocks = config_.film_blocks;
  po.out_dim = io_.outDim();
  po.discrete = io_.discrete;
  po.film_zero_init = config_.film_zero_init;
  policy_ = register_module("policy", FilmPolicy(po));
  projection_ = register_module("projection",
                                torch::nn::Linear(config_.embedding_dim, config_.embedding_dim));
  if (config_.conditioning == "task") {
    if (io_.num_tasks < 1)
      throw ConfigError("model.conditioning task: the env's task count is unknown");
    task_embedding_ = register_module("task_embedding",
                                      torch::nn::Embedding(io_.num_tasks, config_.embedding_dim));
  }
}

torch::Tensor OneShotModelImpl::embedTasks(const torch::Tensor& task_ids) {
  if (!task_embedding_)
    throw ConfigError("embedTasks: the model is not an oracle (model.conditioning task)");
  // An embedding lookup and a normalisation: nothing for bf16 to speed up.
  return torch::nn::functional::normalize(
      task_embedding_->forward(task_ids),
      torch::nn::functional::NormalizeFuncOptions().dim(1).eps(1e-6));
}

torch::Tensor OneShotModelImpl::embed(const DemoInput& demos) {
  // One CNN call for all segments: fewer, larger convolutions run faster here.
  std::vector<torch::Tensor> frames;
  std::vector<int64_t> sizes;
  for (const auto& s : demos.segments) {
    frames.push_back(s.frames);
    sizes.push_back(s.frames.size(0));
  }
  const AutocastScope scope(precision_ == Precision::Bf16);
  FrameEncoder& cnn = demo_frames_ ? demo_frames_ : frames_;
  const auto features = torch::split_with_sizes(cnn->forward(torch::cat(frames, 0)), sizes, 0);
  std::vector<TokenSequence> tokens;
  for (std::size_t i = 0; i < demos.segments.size(); ++i)
    tokens.push_back({features[i], demos.segments[i].lengths});
  return toFloat(demo_->forward(tokens));
}

torch::Tensor OneShotModelImpl::act(const torch::Tensor& states, const torch::Tensor& z) {
  // z is unit length (components ~ 1/sqrt(E)); the FiLM layers see it rescaled to unit
  // variance components, so Adam's per-weight steps move gamma/beta sqrt(E) times faster
  // and the conditioning bites sooner.
  const AutocastScope scope(precision_ == Precision::Bf16);
  const auto zc = z * std::sqrt(static_cast<double>(config_.embedding_dim));
  const auto features = frames_->forward(states, config_.conv_film ? zc : torch::Tensor());
  return toFloat(policy_->forward(features, zc));
}

torch::Tensor OneShotModelImpl::project(const torch::Tensor& z) {
  const AutocastScope scope(precision_ == Precision::Bf16);
  return toFloat(projection_->forward(z));
}

torch::Tensor stackFrames(const torch::Tensor& episode_frames, int k) {
  const int64_t t_len = episode_frames.size(0);
  std::vector<torch::Tensor> slots;
  for (int i = 0; i < k; ++i) {
    auto idx = (torch::arange(t_len, torch::kLong) - (k - 1 - i)).clamp_min(0);
    slots.push_back(episode_frames.index_select(0, idx.to(episode_frames.device())));
  }
  return torch::cat(slots, 1);
}

}  // namespace ssosil_learning
