#pragma once
// PolicyRunner::Impl, private to the policy_runner*.cpp files that define its methods.

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/policy/policy_runner.h"

namespace ssosil_learning {
// Not detail: the data layer's private detail::sizeText is another inline function.
namespace runner_detail {

inline std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// OpenMP's thread count is a per-thread setting: threads the caller created (a ROS
// spinner) start with the default, so each thread applies torch's count once.
inline void initTorchThreadsOnce() {
  thread_local bool done = false;
  if (!done) {
    at::init_num_threads();
    done = true;
  }
}

}  // namespace runner_detail

struct PolicyRunner::Impl {
  PolicyRunnerConfig config;
  std::string dir;
  CheckpointMeta meta;
  ModelConfig model_config;
  OneShotModel model{nullptr};
  int image_size = 0;  // the model's side
  int stack = 1;

  mutable std::mutex mutex;
  // Conditioning.
  bool conditioned = false;
  torch::Tensor z;  // [1, E]
  std::vector<float> z_values;
  DemoSummary summary;
  std::vector<RecordedDemo> recordings;
  int input_w = 0;  // observation size; 0 until fixed
  int input_h = 0;
  // Episode.
  std::vector<std::uint8_t> frames;  // stack slots, oldest first, each S x S x 3
  std::vector<std::uint8_t> resized;
  int seen = 0;
  torch::Tensor last_state;

  // policy_runner.cpp: the checkpoint, its architecture checked against its config.
  void load();

  std::size_t slotBytes() const { return static_cast<std::size_t>(image_size) * image_size * 3; }

  // policy_runner_acting.cpp: the frame stack as the model's state, and its forward pass.
  torch::Tensor stateTensor();
  torch::Tensor forward(const torch::Tensor& state);

  // policy_runner_demos.cpp: a conditioning's demos checked, embedded and applied.
  std::vector<float> embedOne(const RecordedDemo& demo);
  static std::vector<RecordedDemo> oneTaskDemos(std::vector<RecordedDemo> demos);
  DemoSummary summaryOf(const RecordedDemo& demo) const;
  DemoSummary condition(std::vector<RecordedDemo> demos);
};

}  // namespace ssosil_learning
