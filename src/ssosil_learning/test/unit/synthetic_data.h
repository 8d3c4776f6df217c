#pragma once

// Tiny synthetic demo datasets for the learning tests (no bags): every demo of task k ends
// in a frame showing a task-specific colour patch (beside a distractor patch), and its
// actions depend only on k, so a policy can only imitate well by reading the conditioning
// demo's final frame.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"

namespace ssosil_learning {
namespace testing_data {

struct SyntheticSpec {
  std::string env = "synthetic";
  int tasks = 4;
  int demos_per_task = 6;
  int frames = 12;  // per demo (steps + 1)
  int size = 16;
  bool discrete = false;
  bool status_bar = false;  // bottom 2 rows change colour halfway (a "pad press")
  double labelled_fraction = 1.0;
  unsigned seed = 1;
};

struct Synthetic {
  std::shared_ptr<DemoDataset> dataset;
  LabelSet labels;
  std::vector<int> tasks;  // true task per episode
};

inline void setPixel(std::vector<std::uint8_t>& f, std::size_t base, int size, int r, int c,
                     std::uint8_t red, std::uint8_t green, std::uint8_t blue) {
  const std::size_t i = base + (static_cast<std::size_t>(r) * size + c) * 3;
  f[i] = red;
  f[i + 1] = green;
  f[i + 2] = blue;
}

inline Synthetic makeSynthetic(const SyntheticSpec& spec) {
  static const std::uint8_t COLOURS[8][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                                             {255, 255, 0}, {255, 0, 255}, {0, 255, 255},
                                             {255, 128, 0}, {128, 0, 255}};
  std::mt19937 rng(spec.seed);
  std::uniform_int_distribution<int> col(0, spec.size - 1);
  std::uniform_int_distribution<int> row(0, spec.size - 3);  // the bottom 2 rows: status bar
  std::normal_distribution<float> noise(0.0f, 0.05f);
  const std::size_t fb = static_cast<std::size_t>(spec.size) * spec.size * 3;
  const int action_dim = spec.discrete ? 1 : 2;

  Synthetic out;
  std::vector<DemoEpisode> episodes;
  std::vector<std::uint8_t> frames;
  std::vector<float> actions;
  out.labels.env = spec.env;
  for (int d = 0; d < spec.demos_per_task; ++d) {
    for (int task = 0; task < spec.tasks; ++task) {
      DemoEpisode ep;
      char name[32];
      std::snprintf(name, sizeof(name), "demo_%03d.bag", static_cast<int>(episodes.size()));
      ep.file = name;
      ep.seed = static_cast<std::uint32_t>(episodes.size());
      ep.num_frames = spec.frames;
      ep.first_frame = frames.size() / fb;
      ep.first_action = actions.size() / action_dim;
      for (int t = 0; t < spec.frames; ++t) {
        const std::size_t base = frames.size();
        frames.resize(base + fb, 0);
        // A wandering white "agent" plus a grey distractor: the same for every task.
        setPixel(frames, base, spec.size, row(rng), col(rng), 255, 255, 255);
        setPixel(frames, base, spec.size, row(rng), col(rng), 128, 128, 128);
        if (t == spec.frames - 1) {
          // Final frame: the task's colour patch and a distractor patch of another colour,
          // at two of four random places (so a random CNN does not already sort tasks).
          const int p = spec.size / 4;
          const int places[4][2] = {{1, 1}, {1, 2 * p + 1}, {2 * p - 1, 1}, {2 * p - 1, 2 * p + 1}};
          const int target_place = std::uniform_int_distribution<int>(0, 3)(rng);
          const int other_place =
              (target_place + std::uniform_int_distribution<int>(1, 3)(rng)) % 4;
          const auto* c = COLOURS[task % 8];
          const auto* o = COLOURS[(task + std::uniform_int_distribution<int>(1, 7)(rng)) % 8];
          for (int r = 0; r < p; ++r)
            for (int cc = 0; cc < p; ++cc) {
              setPixel(frames, base, spec.size, places[target_place][0] + r,
                       places[target_place][1] + cc, c[0], c[1], c[2]);
              setPixel(frames, base, spec.size, places[other_place][0] + r,
                       places[other_place][1] + cc, o[0], o[1], o[2]);
            }
        }
        if (spec.status_bar && t >= spec.frames / 2) {
          const auto* c = COLOURS[(task + 3) % 8];
          for (int r = spec.size - 2; r < spec.size; ++r)
            for (int cc = 0; cc < spec.size / 2; ++cc)
              setPixel(frames, base, spec.size, r, cc, c[0], c[1], c[2]);
        }
      }
      for (int t = 0; t + 1 < spec.frames; ++t) {
        if (spec.discrete) {
          actions.push_back(static_cast<float>(1 + task % 4));
        } else {
          const double angle = 2.0 * M_PI * task / spec.tasks;
          actions.push_back(static_cast<float>(0.8 * std::cos(angle)) + noise(rng));
          actions.push_back(static_cast<float>(0.8 * std::sin(angle)) + noise(rng));
        }
      }
      const bool labelled =
          d <
          std::max(2, static_cast<int>(std::ceil(spec.labelled_fraction * spec.demos_per_task)));
      if (labelled) {
        out.labels.labelled.push_back({ep.file, task});
      } else {
        out.labels.unlabelled.push_back(ep.file);
      }
      out.tasks.push_back(task);
      episodes.push_back(ep);
    }
  }
  out.dataset = std::make_shared<DemoDataset>(
      DemoDataset::fromMemory(spec.env, spec.size, spec.size, action_dim, spec.discrete,
                              std::move(episodes), std::move(frames), std::move(actions)));
  return out;
}

// A small, fast model for 16x16 synthetic frames.
inline ExperimentConfig tinyConfig() {
  ExperimentConfig c;
  c.env = "synthetic";
  c.seed = 3;
  c.threads = 1;  // tiny models: one thread is as fast, and robust on a busy machine
  c.steps = 150;
  c.checkpoint_every = 0;
  c.plot_script = "none";
  c.model.frame_stack = 2;
  c.model.conv_channels = {8, 16, 16, 16, 16};
  c.model.conv_strides = {2, 2, 1, 1, 1};
  c.model.feature_dim = 32;
  c.model.embedding_dim = 16;
  c.model.hidden = 32;
  c.model.d_model = 16;
  c.loss.contrastive_weight = 1.0;
  c.optim.batch_size = 16;
  c.optim.ssl_batch_size = 8;
  c.optim.lr = 3e-3;
  c.optim.warmup_steps = 10;
  c.optim.cosine_decay = true;
  c.optim.grad_clip_norm = 1.0;
  return c;
}

}  // namespace testing_data
}  // namespace ssosil_learning
