#include "ssosil_learning/model/batch_tensors.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

std::vector<int> evenlySpaced(int count, int max) {
  std::vector<int> out;
  if (max == 1) return {count - 1};  // the segment's end: where the agent got to
  if (max <= 0 || count <= max) {
    for (int i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  for (int i = 0; i < max; ++i)
    out.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (count - 1) / (max - 1))));
  return out;
}

TensorBuilder::TensorBuilder(const FrameStore& store, const ModelConfig& model)
    : store_(store), model_(model) {
  const DemoDataset& ds = store_.dataset();
  if (model_.demo_encoder == "compositional") {
    if (model_.status_rows > 0)
      blank_rows_ = std::max(
          1, static_cast<int>(std::lround(model_.status_rows * static_cast<double>(store_.size()) /
                                          ds.imageHeight())));
    first_press_.resize(ds.numEpisodes());
    for (std::size_t e = 0; e < ds.numEpisodes(); ++e)
      first_press_[e] = firstStatusChange(ds, e, model_.status_rows);
  }
}

std::vector<std::vector<int>> TensorBuilder::tokenFrames(std::size_t episode) const {
  const int n = store_.dataset().episode(episode).num_frames;
  if (model_.demo_encoder == "final_frame") return {{n - 1}};
  if (model_.demo_encoder == "transformer") return {evenlySpaced(n, model_.max_demo_frames)};
  return {evenlySpaced(first_press_[episode] + 1, model_.max_demo_frames), {n - 1}};
}

torch::Tensor TensorBuilder::gather(const std::vector<Token>& tokens,
                                    const std::vector<AugmentParams>* params,
                                    const Augmenter* augmenter) const {
  const int k = model_.frame_stack;
  const int s = store_.size();
  const std::size_t bytes = store_.frameBytes();
  const int64_t m = static_cast<int64_t>(tokens.size());
  // Pixel-interleaved [M, S, S, k, 3]: the channels-last layout of [M, k * 3, S, S], the one
  // the convolutions take, so no copy goes between this buffer and the first convolution
  // but the conversion to floats.
  auto raw = torch::empty({m, s, s, k, 3}, torch::kUInt8);
  std::uint8_t* const base = raw.data_ptr<std::uint8_t>();
  const std::size_t pixels = static_cast<std::size_t>(s) * s;
  std::vector<std::uint8_t> blanked(bytes), augmented(bytes);
  for (int64_t j = 0; j < m; ++j) {
    const Token& tok = tokens[static_cast<std::size_t>(j)];
    std::uint8_t* const out = base + static_cast<std::size_t>(j) * bytes * k;
    for (int i = 0; i < k; ++i) {
      const std::uint8_t* src = store_.frame(tok.episode, stackedFrameIndex(tok.t, k, i));
      if (tok.blank) {
        std::memcpy(blanked.data(), src, bytes);
        std::memset(blanked.data() + (s - blank_rows_) * s * 3, 0,
                    static_cast<std::size_t>(blank_rows_) * s * 3);
        src = blanked.data();
      }
      if (augmenter && params) {
        augmenter->apply((*params)[tok.demo], src, augmented.data(), s);
        src = augmented.data();
      }
      if (k == 1) {
        std::memcpy(out, src, bytes);
        continue;
      }
      std::uint8_t* dst = out + 3 * i;
      for (std::size_t p = 0; p < pixels; ++p, src += 3, dst += 3 * k) {
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
      }
    }
  }
  // Channel c = 3 * frame + rgb, oldest frame first; the float tensor keeps these strides.
  return raw.view({m, s, s, 3 * k}).permute({0, 3, 1, 2}).to(torch::kFloat).div_(255.0);
}

torch::Tensor TensorBuilder::states(const std::vector<std::size_t>& episodes,
                                    const std::vector<int>& t) const {
  std::vector<Token> tokens;
  tokens.reserve(episodes.size());
  for (std::size_t i = 0; i < episodes.size(); ++i) tokens.push_back({episodes[i], t[i], false, 0});
  return gather(tokens, nullptr, nullptr);
}

torch::Tensor TensorBuilder::actions(const std::vector<std::size_t>& episodes,
                                     const std::vector<int>& t) const {
  const DemoDataset& ds = store_.dataset();
  const int64_t n = static_cast<int64_t>(episodes.size());
  if (ds.discreteActions()) {
    auto out = torch::empty({n}, torch::kLong);
    auto* p = out.data_ptr<int64_t>();
    for (int64_t i = 0; i < n; ++i) {
      const float a = ds.action(episodes[i], t[i])[0];
      const auto c = static_cast<int64_t>(std::lround(a));
      if (c < 0 || c >= ds.numActionClasses())
        throw DataError("demo " + ds.episode(episodes[i]).file + ": action index out of range");
      p[i] = c;
    }
    return out;
  }
  const int a_dim = ds.actionDim();
  auto out = torch::empty({n, a_dim}, torch::kFloat);
  auto* p = out.data_ptr<float>();
  for (int64_t i = 0; i < n; ++i)
    std::memcpy(p + i * a_dim, ds.action(episodes[i], t[i]), sizeof(float) * a_dim);
  return out;
}

DemoInput TensorBuilder::demos(const std::vector<std::size_t>& episodes, const Augmenter* augmenter,
                               std::mt19937* rng) const {
  std::vector<AugmentParams> params;
  if (augmenter && rng)
    for (std::size_t d = 0; d < episodes.size(); ++d) params.push_back(augmenter->sample(*rng));
  const bool augment = !params.empty();

  const int num_segments = model_.demo_encoder == "compositional" ? 2 : 1;
  std::vector<std::vector<Token>> tokens(num_segments);
  DemoInput input;
  input.segments.resize(num_segments);
  for (std::size_t d = 0; d < episodes.size(); ++d) {
    const auto frames = tokenFrames(episodes[d]);
    for (int s = 0; s < num_segments; ++s) {
      const bool blank = num_segments == 2 && s == 1 && blank_rows_ > 0;
      for (int t : frames[s]) tokens[s].push_back({episodes[d], t, blank, static_cast<int>(d)});
      input.segments[s].lengths.push_back(static_cast<int64_t>(frames[s].size()));
    }
  }
  for (int s = 0; s < num_segments; ++s)
    input.segments[s].frames =
        gather(tokens[s], augment ? &params : nullptr, augment ? augmenter : nullptr);
  return input;
}

DemoInput concatDemoInputs(const std::vector<DemoInput>& inputs) {
  DemoInput out;
  if (inputs.empty()) return out;
  const std::size_t num_segments = inputs[0].segments.size();
  out.segments.resize(num_segments);
  for (std::size_t s = 0; s < num_segments; ++s) {
    std::vector<torch::Tensor> frames;
    for (const auto& in : inputs) {
      frames.push_back(in.segments.at(s).frames);
      const auto& l = in.segments[s].lengths;
      out.segments[s].lengths.insert(out.segments[s].lengths.end(), l.begin(), l.end());
    }
    out.segments[s].frames = torch::cat(frames, 0);
  }
  return out;
}

DemoInput demoInputTo(const DemoInput& input, const torch::Device& device) {
  DemoInput out = input;
  for (auto& s : out.segments) s.frames = s.frames.to(device);
  return out;
}

DemoInput sliceDemoInput(const DemoInput& input, int64_t begin, int64_t end) {
  DemoInput out;
  for (const DemoFrames& s : input.segments) {
    const auto first = s.lengths.begin();
    const int64_t f0 = std::accumulate(first, first + begin, int64_t{0});
    const int64_t f1 = std::accumulate(first + begin, first + end, f0);
    out.segments.push_back({s.frames.slice(0, f0, f1), {first + begin, first + end}});
  }
  return out;
}

std::vector<float> embedEpisodes(OneShotModel& model, const TensorBuilder& builder,
                                 const std::vector<std::size_t>& episodes,
                                 const torch::Device& device, int chunk) {
  const bool was_training = model->is_training();
  model->eval();
  torch::NoGradGuard no_grad;
  std::vector<float> out;
  for (std::size_t begin = 0; begin < episodes.size(); begin += chunk) {
    const std::size_t end = std::min(episodes.size(), begin + static_cast<std::size_t>(chunk));
    const std::vector<std::size_t> part(episodes.begin() + begin, episodes.begin() + end);
    const auto z = model->embed(demoInputTo(builder.demos(part), device))
                       .to(torch::kCPU, torch::kFloat)
                       .contiguous();
    out.insert(out.end(), z.data_ptr<float>(), z.data_ptr<float>() + z.numel());
  }
  model->train(was_training);
  return out;
}

}  // namespace ssosil_learning
