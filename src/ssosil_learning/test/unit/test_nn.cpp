#include <ATen/autocast_mode.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <random>

#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/model/augment.h"
#include "ssosil_learning/model/batch_tensors.h"
#include "ssosil_learning/model/demo_encoder.h"
#include "ssosil_learning/model/frame_encoder.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/model/precision.h"
#include "ssosil_learning/util/errors.h"
#include "synthetic_data.h"

using namespace ssosil_learning;
using testing_data::makeSynthetic;
using testing_data::SyntheticSpec;

namespace {

ModelConfig smallModel(const std::string& encoder) {
  ModelConfig m = testing_data::tinyConfig().model;
  m.demo_encoder = encoder;
  return m;
}

// The continuous-action model of `smallModel(kind)` on 16x16 frames (conv FiLM with the
// final-frame encoder).
OneShotModel smallContinuousModel(const std::string& kind) {
  ModelConfig m = smallModel(kind);
  m.conv_film = kind == "final_frame";
  ModelIo io;
  io.image_size = 16;
  io.action_dim = 2;
  return OneShotModel(m, io);
}

DemoInput randomDemos(const std::vector<int64_t>& lengths, int channels, int size,
                      int segments = 1) {
  DemoInput in;
  int64_t total = 0;
  for (auto l : lengths) total += l;
  for (int s = 0; s < segments; ++s)
    in.segments.push_back({torch::rand({total, channels, size, size}), lengths});
  return in;
}

}  // namespace

TEST(FrameEncoder, ShapesAndFilm) {
  torch::manual_seed(0);
  FrameEncoderOptions o;
  o.in_channels = 6;
  o.image_size = 32;
  o.channels = {8, 16, 16, 32, 32};
  o.strides = {2, 1, 2, 1, 1};
  o.feature_dim = 24;
  o.film_dim = 10;
  FrameEncoder enc(o);
  const auto x = torch::rand({5, 6, 32, 32});
  const auto plain = enc->forward(x);
  EXPECT_EQ(plain.sizes(), (std::vector<int64_t>{5, 24}));
  const auto z = torch::randn({5, 10});
  const auto modulated = enc->forward(x, z);
  EXPECT_EQ(modulated.sizes(), plain.sizes());
  EXPECT_FALSE(torch::allclose(plain, modulated));  // z acts on the conv layers
  // Without z the same weights run unmodulated.
  EXPECT_TRUE(torch::equal(plain, enc->forward(x, torch::Tensor())));
}

TEST(FrameEncoder, InputScaleMultipliesCentredPixels) {
  FrameEncoderOptions o;
  o.image_size = 16;
  o.channels = {4, 4, 4, 4, 4};
  o.feature_dim = 8;
  torch::manual_seed(0);
  FrameEncoder plain(o);
  o.input_scale = 4.0;
  torch::manual_seed(0);
  FrameEncoder scaled(o);
  const auto x = torch::rand({3, 6, 16, 16});
  // Same weights: scaling the centred input by 4 is the plain encoder on 0.5 + 4 (x - 0.5).
  EXPECT_TRUE(
      torch::allclose(scaled->forward(x), plain->forward(0.5 + 4.0 * (x - 0.5)), 1e-4, 1e-5));
  EXPECT_FALSE(torch::allclose(scaled->forward(x), plain->forward(x)));
}

TEST(OneShotModel, FilmZeroInitStartsIndependentOfZ) {
  for (const bool zero : {false, true}) {
    torch::manual_seed(0);
    ModelConfig m = smallModel("final_frame");
    m.conv_film = true;
    m.film_zero_init = zero;
    ModelIo io;
    io.image_size = 16;
    io.action_dim = 2;
    OneShotModel model(m, io);
    const auto states = torch::rand({1, 6, 16, 16}).expand({4, 6, 16, 16}).contiguous();
    const auto z = torch::nn::functional::normalize(
        torch::randn({4, m.embedding_dim}), torch::nn::functional::NormalizeFuncOptions().dim(1));
    const auto a = model->act(states, z);
    // Every row sees the same state: at the identity, z changes nothing until trained.
    EXPECT_EQ(torch::allclose(a, a[0].expand_as(a), 1e-6, 1e-7), zero) << zero;
  }
}

TEST(OneShotModel, OutputShapes) {
  torch::manual_seed(0);
  for (const std::string kind : {"final_frame", "transformer", "compositional"}) {
    OneShotModel model = smallContinuousModel(kind);
    const int segments = kind == "compositional" ? 2 : 1;
    const auto z = model->embed(randomDemos({3, 1, 4}, 6, 16, segments));
    EXPECT_EQ(z.sizes(), (std::vector<int64_t>{3, 16})) << kind;
    EXPECT_TRUE(torch::allclose(z.norm(2, 1), torch::ones({3}), 1e-4, 1e-5)) << kind;
    const auto a = model->act(torch::rand({3, 6, 16, 16}), z);
    EXPECT_EQ(a.sizes(), (std::vector<int64_t>{3, 2})) << kind;
    EXPECT_LE(a.abs().max().item<float>(), 1.0f);
    EXPECT_EQ(model->project(z).sizes(), z.sizes());
  }
  ModelIo io;
  io.image_size = 16;
  io.discrete = true;
  io.num_classes = 5;
  OneShotModel model(smallModel("final_frame"), io);
  const auto logits = model->act(torch::rand({4, 6, 16, 16}), torch::randn({4, 16}));
  EXPECT_EQ(logits.sizes(), (std::vector<int64_t>{4, 5}));
}

TEST(OneShotModel, SeparateFrameEncoderKeepsThePolicyCnnOutOfTheEmbedding) {
  torch::manual_seed(0);
  ModelConfig m = smallModel("final_frame");
  m.conv_film = true;
  ModelIo io;
  io.image_size = 16;
  io.action_dim = 2;
  const DemoInput demos = randomDemos({2, 1}, 6, 16, 1);
  for (const bool shared : {true, false}) {
    m.shared_frame_encoder = shared;
    OneShotModel model(m, io);
    bool has_demo_cnn = false;
    for (const auto& p : model->named_parameters())
      has_demo_cnn = has_demo_cnn || p.key().rfind("demo_frame_encoder.", 0) == 0;
    EXPECT_EQ(has_demo_cnn, !shared);
    const auto before = model->embed(demos).clone();
    {
      // Perturb the policy's CNN only: the embedding moves exactly when the CNN is shared.
      torch::NoGradGuard no_grad;
      for (auto& p : model->named_parameters())
        if (p.key().rfind("frame_encoder.", 0) == 0) p.value().add_(0.5);
    }
    EXPECT_EQ(torch::equal(model->embed(demos), before), !shared) << "shared " << shared;
  }
}

TEST(OneShotModel, FrameStackingRepeatsFrameZero) {
  // Frame t is filled with the value t.
  const auto frames = torch::arange(5, torch::kFloat).view({5, 1, 1, 1}).expand({5, 3, 2, 2});
  const auto stacked = stackFrames(frames.contiguous(), 3);
  ASSERT_EQ(stacked.sizes(), (std::vector<int64_t>{5, 9, 2, 2}));
  const std::vector<std::vector<float>> expect = {
      {0, 0, 0}, {0, 0, 1}, {0, 1, 2}, {1, 2, 3}, {2, 3, 4}};
  for (int t = 0; t < 5; ++t)
    for (int slot = 0; slot < 3; ++slot)
      EXPECT_EQ(stacked[t][3 * slot][0][0].item<float>(), expect[t][slot]) << t << " " << slot;
  EXPECT_EQ(stackedFrameIndex(0, 2, 0), 0);
  EXPECT_EQ(stackedFrameIndex(4, 2, 0), 3);
}

TEST(Precision, Bf16NeedsTheCpuInstructionsAndAutoFallsBack) {
  EXPECT_EQ(resolvePrecision("fp32", "precision", false), Precision::Fp32);
  EXPECT_EQ(resolvePrecision("fp32", "precision", true), Precision::Fp32);
  EXPECT_EQ(resolvePrecision("auto", "precision", false), Precision::Fp32);
  EXPECT_EQ(resolvePrecision("auto", "precision", true), Precision::Bf16);
  EXPECT_EQ(resolvePrecision("bf16", "precision", true), Precision::Bf16);
  try {
    resolvePrecision("bf16", "policy: precision", false);
    FAIL() << "bf16 without the instructions must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("policy: precision"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("avx512_bf16"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolvePrecision("fp16", "precision", true), ConfigError);
  EXPECT_STREQ(precisionName(Precision::Bf16), "bf16");
}

TEST(OneShotModel, Bf16PassesAgreeWithFp32WithinBf16Rounding) {
  for (const std::string kind : {"final_frame", "compositional"}) {
    torch::manual_seed(0);
    OneShotModel model = smallContinuousModel(kind);
    model->eval();
    torch::NoGradGuard no_grad;
    const auto demos = randomDemos({3, 1, 4}, 6, 16, kind == "compositional" ? 2 : 1);
    const auto states = torch::rand({3, 6, 16, 16});
    const auto z32 = model->embed(demos);
    const auto a32 = model->act(states, z32);
    const auto p32 = model->project(z32);

    model->setPrecision(Precision::Bf16);
    const auto z16 = model->embed(demos);
    const auto a16 = model->act(states, z32);
    const auto p16 = model->project(z32);
    EXPECT_FALSE(at::autocast::is_cpu_enabled()) << "a pass must restore the caller's state";
    for (const auto& t : {z16, a16, p16}) EXPECT_EQ(t.scalar_type(), torch::kFloat) << kind;
    EXPECT_FALSE(torch::equal(z16, z32)) << kind << ": the bf16 pass ran in fp32";
    // bf16 keeps 8 bits of mantissa: each layer rounds by ~0.4 % (here ~0.003 in all).
    const auto diff = [](const torch::Tensor& a, const torch::Tensor& b) {
      return (a - b).abs().max().item<float>();
    };
    EXPECT_LT(diff(z16, z32), 0.02f) << kind;
    EXPECT_LT(diff(a16, a32), 0.02f) << kind;
    EXPECT_LT(diff(p16, p32), 0.02f) << kind;
    EXPECT_TRUE(torch::allclose(z16.norm(2, 1), torch::ones({3}), 1e-4, 1e-5))
        << kind << ": z is normalised in fp32";

    model->setPrecision(Precision::Fp32);
    EXPECT_TRUE(torch::equal(model->embed(demos), z32)) << kind;
  }
}

TEST(TensorBuilder, StatesStackDatasetFrames) {
  SyntheticSpec spec;
  spec.tasks = 2;
  spec.demos_per_task = 2;
  const auto data = makeSynthetic(spec);
  ModelConfig m = smallModel("final_frame");
  const FrameStore store(*data.dataset, 0);
  const TensorBuilder builder(store, m);
  const auto states = builder.states({1, 1}, {0, 5});
  ASSERT_EQ(states.sizes(), (std::vector<int64_t>{2, 6, 16, 16}));
  auto frameTensor = [&](std::size_t e, int t) {
    return torch::from_blob(const_cast<std::uint8_t*>(data.dataset->frame(e, t)), {16, 16, 3},
                            torch::kUInt8)
        .permute({2, 0, 1})
        .to(torch::kFloat)
        .div(255.0);
  };
  // t = 0: frame 0 twice; t = 5: frames 4 and 5, oldest first.
  EXPECT_TRUE(torch::allclose(states[0].slice(0, 0, 3), frameTensor(1, 0)));
  EXPECT_TRUE(torch::allclose(states[0].slice(0, 3, 6), frameTensor(1, 0)));
  EXPECT_TRUE(torch::allclose(states[1].slice(0, 0, 3), frameTensor(1, 4)));
  EXPECT_TRUE(torch::allclose(states[1].slice(0, 3, 6), frameTensor(1, 5)));
  const auto actions = builder.actions({1}, {3});
  EXPECT_FLOAT_EQ(actions[0][0].item<float>(), data.dataset->action(1, 3)[0]);

  // Demo tokens: the final frame (final_frame encoder).
  const auto demos = builder.demos({0, 3});
  ASSERT_EQ(demos.segments.size(), 1u);
  EXPECT_EQ(demos.segments[0].lengths, (std::vector<int64_t>{1, 1}));
  EXPECT_TRUE(torch::allclose(demos.segments[0].frames[1].slice(0, 3, 6), frameTensor(3, 11)));
}

TEST(TensorBuilder, CompositionalSegments) {
  SyntheticSpec spec;
  spec.status_bar = true;
  spec.tasks = 2;
  spec.demos_per_task = 2;
  spec.frames = 10;
  const auto data = makeSynthetic(spec);
  EXPECT_EQ(firstStatusChange(*data.dataset, 0, 2), 5);  // changes at frames / 2
  ModelConfig m = smallModel("compositional");
  m.frame_stack = 1;
  m.max_demo_frames = 4;
  const FrameStore store(*data.dataset, 0);
  const TensorBuilder builder(store, m);
  const auto tokens = builder.tokenFrames(0);
  EXPECT_EQ(tokens[0], (std::vector<int>{0, 2, 3, 5}));  // 0..5 subsampled to 4
  EXPECT_EQ(tokens[1], (std::vector<int>{9}));
  const auto demos = builder.demos({0});
  ASSERT_EQ(demos.segments.size(), 2u);
  // The final frame's status bar (rows 14-15) is blanked; the rest is kept.
  const auto last = demos.segments[1].frames[0];
  EXPECT_EQ(last.slice(1, 14, 16).abs().sum().item<float>(), 0.0f);
  EXPECT_GT(last.slice(1, 0, 14).sum().item<float>(), 0.0f);
  EXPECT_EQ(evenlySpaced(3, 0), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(evenlySpaced(11, 3), (std::vector<int>{0, 5, 10}));
  EXPECT_EQ(evenlySpaced(11, 1), (std::vector<int>{10}));
  // One token per segment: the first press and the final frame.
  m.max_demo_frames = 1;
  const TensorBuilder ends(store, m);
  EXPECT_EQ(ends.tokenFrames(0), (std::vector<std::vector<int>>{{5}, {9}}));
}

TEST(DemoEncoder, TransformerPaddingMaskInvariance) {
  torch::manual_seed(1);
  ModelConfig m = smallModel("transformer");
  DemoEncoder enc(m, 12);
  enc->eval();
  torch::NoGradGuard no_grad;
  const auto short_demo = torch::randn({5, 12});
  const auto long_demo = torch::randn({10, 12});
  const auto alone = enc->forward({TokenSequence{short_demo, {5}}});
  // Batched with a longer demo, the short one is padded to 10 tokens: z must not change.
  const auto batched = enc->forward({TokenSequence{torch::cat({long_demo, short_demo}), {10, 5}}});
  EXPECT_TRUE(torch::allclose(alone[0], batched[1], 1e-5, 1e-5));
  // The tokens do matter.
  const auto other = enc->forward({TokenSequence{short_demo.flip(0), {5}}});
  EXPECT_FALSE(torch::allclose(alone[0], other[0], 1e-4, 1e-4));

  ModelConfig c = smallModel("compositional");
  DemoEncoder comp(c, 12);
  comp->eval();
  const auto s2 = torch::randn({1, 12});
  const auto z1 = comp->forward({TokenSequence{short_demo, {5}}, TokenSequence{s2, {1}}});
  const auto z2 = comp->forward({TokenSequence{torch::cat({long_demo, short_demo}), {10, 5}},
                                 TokenSequence{torch::cat({torch::randn({1, 12}), s2}), {1, 1}}});
  EXPECT_EQ(z1.sizes(), (std::vector<int64_t>{1, 16}));
  EXPECT_TRUE(torch::allclose(z1[0], z2[1], 1e-5, 1e-5));
}

TEST(Augment, SeededCropAndFlips) {
  AugmentConfig cfg;
  Augmenter aug(cfg);
  std::mt19937 a(7), b(7);
  const auto pa = aug.sample(a);
  const auto pb = aug.sample(b);
  EXPECT_EQ(pa.x, pb.x);
  EXPECT_EQ(pa.hflip, pb.hflip);
  EXPECT_GE(pa.width * pa.height, cfg.crop_scale_min - 1e-9);
  EXPECT_LE(pa.x + pa.width, 1.0 + 1e-9);

  // Full crop + both flips = rotation by 180 degrees.
  std::vector<std::uint8_t> src(4 * 4 * 3), dst(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) src[i] = static_cast<std::uint8_t>(i);
  AugmentParams p;
  p.hflip = p.vflip = true;
  aug.apply(p, src.data(), dst.data(), 4);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_EQ(dst[(r * 4 + c) * 3 + ch], src[((3 - r) * 4 + (3 - c)) * 3 + ch]);
}

TEST(Augment, PixelNoiseKeepsTheLayoutAndRepeatsPerView) {
  // Pinpad's views: no crop, no flips, noise only; every pixel stays in place.
  AugmentConfig cfg;
  cfg.crop_scale_min = cfg.crop_scale_max = 1.0;
  cfg.crop_ratio_min = cfg.crop_ratio_max = 1.0;
  cfg.hflip_prob = cfg.vflip_prob = 0.0;
  cfg.noise_std = 10.0;
  const Augmenter aug(cfg);
  std::mt19937 rng(3);
  const AugmentParams p = aug.sample(rng), q = aug.sample(rng);
  EXPECT_NE(p.noise_seed, q.noise_seed);

  const int size = 16;
  std::vector<std::uint8_t> src(size * size * 3, 128), a(src.size()), b(src.size()), c(src.size());
  src[0] = 0;  // noise saturates at the range's ends
  src[1] = 255;
  aug.apply(p, src.data(), a.data(), size);
  aug.apply(p, src.data(), b.data(), size);
  aug.apply(q, src.data(), c.data(), size);
  EXPECT_EQ(a, b);  // one view: the same noise on every frame
  EXPECT_NE(a, c);
  double sum = 0, sq = 0;
  for (std::size_t i = 2; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - 128.0;
    sum += d;
    sq += d * d;
  }
  const double n = static_cast<double>(a.size() - 2);
  EXPECT_NEAR(sum / n, 0.0, 1.5);
  EXPECT_NEAR(std::sqrt(sq / n), 10.0, 1.5);

  // Off by default: the views of a config without noise draw no noise seed.
  AugmentConfig plain = cfg;
  plain.noise_std = 0.0;
  std::mt19937 r1(3);
  EXPECT_EQ(Augmenter(plain).sample(r1).noise_seed, 0u);
  cfg.noise_std = -1.0;
  EXPECT_THROW(cfg.validate(), ConfigError);
}
