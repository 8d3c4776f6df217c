#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

class DemoDataset;

// A demo the policy cannot be conditioned on: of another environment or image size, empty,
// truncated or unreadable. The runner keeps its previous conditioning.
class DemoError : public DataError {
 public:
  explicit DemoError(const std::string& what) : DataError(what) {}
};

struct PolicyRunnerConfig {
  std::string checkpoint;  // a checkpoint directory, or a run directory (its `latest`)
  // Environment the caller drives; a checkpoint of another one is refused. Empty: any.
  std::string env;
  // torch intra-op threads, set at construction (torch::set_num_threads is process-wide).
  // One is fastest for one observation at a time on 2 cores (bench/policy_bench.sh) and
  // leaves a core to the sim; 0 leaves the count as the entry point set it.
  int threads = 1;
  // Arithmetic of the forward passes: "fp32", "bf16" or "auto" (bf16 where the CPU has
  // avx512_bf16 or amx_bf16); any checkpoint runs in either, whatever it was trained in.
  std::string precision = "fp32";
  // Size of the observations the policy gets, before resizing to the model's image size
  // (0: any square size). Demos may have any square size; both are resized to the model's.
  int image_width = 0;
  int image_height = 0;
  // One forward pass on a blank observation after each new conditioning, so the first real
  // step does not pay for oneDNN's primitive set-up.
  bool warm_up = true;

  void validate() const;  // throws ConfigError naming the field
};

// A demo gathered in memory (e.g. played with rosbag play): rgb8 HWC frames back to back.
struct RecordedDemo {
  std::string env;  // of its episode info; must match the checkpoint's ("": unknown)
  int width = 0;
  int height = 0;
  int num_frames = 0;
  std::vector<std::uint8_t> frames;  // num_frames * width * height * 3 bytes
  // From the episode info: steps + 1 frames are expected (-1: unknown, not checked), so a
  // demo that lost frames is refused as truncated.
  int expected_frames = -1;
  int task_id = -1;  // informational
  std::string task_name;
  std::uint32_t seed = 0;
  std::string source;  // shown in messages, e.g. "topic /demo" or a bag path
  // A bag whose content digest matched its frames (false: played, or a bag without one).
  bool verified = false;
};

// What the current conditioning came from.
struct DemoSummary {
  std::string source;
  std::string env;
  int task_id = -1;
  std::string task_name;
  std::uint32_t seed = 0;
  int num_frames = 0;
  int width = 0;
  int height = 0;
  bool verified = false;  // see RecordedDemo::verified
  // Several demos (setDemos): each one's summary in the order given, duplicates dropped
  // (empty for one demo). The fields above are then the first one's, except source (all of
  // them), num_frames (their sum) and verified (all verified).
  std::vector<DemoSummary> parts;
};

// Where a checkpoint came from (its meta.yaml), for result files.
struct CheckpointSummary {
  std::string dir;
  std::string env;
  std::int64_t step = 0;
  std::string dataset_fingerprint;
  std::string labels_file;
  std::string git_commit;
  double compute_seconds = 0.0;  // training wall time
  std::string created;
};

// One action. Continuous: `continuous` holds action_dim values in [-1, 1]; discrete:
// `index` is the argmax class. On failure ok is false and `error` says why (hot path: no
// exceptions).
struct PolicyAction {
  bool ok = false;
  std::string error;
  bool discrete = false;
  std::vector<float> continuous;
  int index = 0;
  int frame = 0;  // frames seen this episode, this one included, minus one

  explicit operator bool() const { return ok; }
};

// One-shot policy of a trained checkpoint, torch-free to callers: condition it on one demo
// (z is computed once, exactly as the trainer embeds demos: frames resized with INTER_AREA
// to the model's image size, tokens per the demo encoder), then ask for one action per
// observation. Frames are stacked per the model config (frame 0 repeated at an episode's
// start, as in training). Inference runs under eval() and NoGradGuard on the CPU. Thread-safe
// (one mutex), but one caller at a time is the intended use.
class PolicyRunner {
 public:
  // Loads meta.yaml (the resolved training config and model io) and model.pt, never the
  // optimizer state. Throws CheckpointError for a missing directory or file, a checkpoint
  // of another env, a config.yaml of the run whose model section differs from the
  // checkpoint's, or a model.pt that does not fit the architecture; ConfigError for a bad
  // config.
  explicit PolicyRunner(const PolicyRunnerConfig& config);
  ~PolicyRunner();
  PolicyRunner(const PolicyRunner&) = delete;
  PolicyRunner& operator=(const PolicyRunner&) = delete;

  // Conditions on the demo bag at `bag_path`, read and validated by the dataset loader: a
  // bag of our recorder, or any bag with one image topic (`image_topic`, or found when the
  // bag has exactly one; actions and episode info optional). Throws DemoError (previous
  // conditioning kept).
  DemoSummary setDemoFromBag(const std::string& bag_path, const std::string& image_topic = "");
  // Conditions on episode `episode` of a loaded dataset. Throws DemoError.
  DemoSummary setDemo(const DemoDataset& dataset, std::size_t episode);
  // Conditions on a demo gathered in memory. Throws DemoError.
  DemoSummary setDemo(const RecordedDemo& demo);
  // Conditions on several demos of one task: z is the normalised mean of their embeddings,
  // each embedded as setDemo would. Demos with the same frames count once, so a list with
  // duplicates conditions as its unique demos do, and k copies of a demo as the demo alone.
  // Throws DemoError (previous conditioning kept) for an empty list, a demo setDemo would
  // refuse, or demos recorded for different tasks (both named).
  DemoSummary setDemos(const std::vector<RecordedDemo>& demos);
  DemoSummary setDemosFromBags(const std::vector<std::string>& bag_paths,
                               const std::string& image_topic = "");
  DemoSummary setDemos(const DemoDataset& dataset, const std::vector<std::size_t>& episodes);
  // An oracle checkpoint (model.conditioning: task, the baseline that bounds the one-shot
  // policy) is conditioned on the demo's true task (its episode info) instead of its frames;
  // a demo without a known task is refused.
  bool isOracle() const;

  // Starts a new episode: the frame stack empties.
  void resetEpisode();
  // The action for the observation `rgb` (rgb8 HWC, w x h) following the frames seen since
  // resetEpisode(). Fails (ok = false) when unconditioned or for a wrong image size.
  PolicyAction act(const std::uint8_t* rgb, int w, int h);

  bool conditioned() const;
  DemoSummary demo() const;  // empty source when unconditioned
  // The demos as accepted, duplicates dropped (to condition another runner alike).
  std::vector<RecordedDemo> demoRecordings() const;
  std::vector<float> embedding() const;  // z, embeddingDim() values; empty if unconditioned

  const std::string& env() const;
  const std::string& checkpointDir() const;
  std::int64_t step() const;  // training step of the checkpoint
  CheckpointSummary checkpoint() const;
  const ExperimentConfig& trainerConfig() const;
  int modelImageSize() const;
  int frameStack() const;
  bool discrete() const;
  int actionDim() const;      // continuous values per action (discrete: 1)
  int actionClasses() const;  // discrete: the number of actions (pinpad 5); continuous: 0
  int embeddingDim() const;
  int numThreads() const;  // torch's intra-op threads as set

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssosil_learning
