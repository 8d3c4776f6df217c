// policy_bench: latency of the one-shot policy, image -> action, beside the bare model forward
// pass (policy_bench --help).
#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/policy/policy_runner.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "tool_cli.h"

namespace {

namespace fs = std::filesystem;
using namespace ssosil_learning;
using Clock = std::chrono::steady_clock;

const char* DESCRIPTION =
    "Latency of the one-shot policy, image -> action (PolicyRunner::act: resize, frame stack,\n"
    "tensor, forward, clip), beside the bare forward pass of the same model (loaded on its\n"
    "own; a state of the same shape, the same z) in the same run, interleaved so both see the\n"
    "same machine load, over --steps steps of the demo's frames replayed as observations. No\n"
    "ROS. Give one of --checkpoint and --config; with --config an untrained checkpoint of its\n"
    "model is made first in a temp dir (the speed of a forward pass does not depend on the\n"
    "weights).\n";

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

// An untrained checkpoint of `config`'s model for `demo`'s env and image size: one step of
// the trainer on a two-episode dataset copied from the demo.
std::string makeCheckpoint(ExperimentConfig config, const DemoDataset& demo,
                           const std::string& dir) {
  std::vector<DemoEpisode> eps;
  std::vector<std::uint8_t> frames;
  std::vector<float> actions;
  LabelSet labels;
  labels.env = demo.env();
  for (int copy = 0; copy < 2; ++copy) {
    DemoEpisode ep = demo.episode(0);
    ep.file = "copy" + std::to_string(copy) + ".bag";
    eps.push_back(ep);
    frames.insert(frames.end(), demo.frame(0, 0),
                  demo.frame(0, 0) + demo.frameBytes() * ep.num_frames);
    for (int t = 0; t < ep.numSteps(); ++t)
      actions.insert(actions.end(), demo.action(0, t), demo.action(0, t) + demo.actionDim());
    labels.labelled.push_back({ep.file, 0});
  }
  // A built-in env's other tasks are held out; a scene's demo is its dataset's only task.
  for (int t = 1; t < builtInNumTasks(demo.env()); ++t) labels.held_out_tasks.push_back(t);
  auto ds = std::make_shared<DemoDataset>(
      DemoDataset::fromMemory(demo.env(), demo.imageWidth(), demo.imageHeight(), demo.actionDim(),
                              demo.discreteActions(), eps, frames, actions));
  config.env = demo.env();
  config.steps = 1;
  config.run_dir = dir;
  config.resume = false;
  config.plot_script = "none";
  config.checkpoint_every = 0;
  config.optim.batch_size = 4;
  config.optim.pseudo_batch_size = 4;
  config.optim.ssl_batch_size = 2;
  Trainer trainer(config, ds, labels);
  trainer.run({});
  return dir;
}

// The checkpoint's model loaded by itself (the model layer, as the runner loads it), for the
// bare forward pass beside act(): a state of the runner's shape, the runner's z.
class BareModel {
 public:
  BareModel(const std::string& checkpoint, const std::vector<float>& z, Precision precision) {
    const std::string dir = resolveCheckpoint(checkpoint);
    const CheckpointMeta meta = readCheckpointMeta(dir);
    model_ = OneShotModel(meta.config.model, meta.io);
    loadModelState(dir, model_);
    model_->eval();
    model_->setPrecision(precision);
    const int s = meta.io.image_size;
    state_ = torch::rand({1, 3 * meta.config.model.frame_stack, s, s});
    z_ = torch::tensor(z).unsqueeze(0);
  }
  void forward() {
    torch::NoGradGuard no_grad;
    model_->act(state_, z_);
  }

 private:
  OneShotModel model_{nullptr};
  torch::Tensor state_, z_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(DESCRIPTION, "policy_bench");
  std::string checkpoint, config_path, demo_bag;
  std::vector<std::string> overrides;
  int steps = 2000, threads = 1, warmup = 50;
  std::string precision = "fp32";
  CLI::Option* checkpoint_opt =
      app.add_option("--checkpoint", checkpoint, "a trained checkpoint or run dir");
  CLI::Option* config_opt =
      app.add_option("--config", config_path,
                     "trainer YAML; an untrained checkpoint of its model is made in a temp dir");
  cli::addOverrides(app, overrides)
      ->description("config override (with --config), repeatable, e.g. --set model.image_size=64");
  app.add_option("--demo", demo_bag, "demo bag whose frames are replayed as observations")
      ->required();
  app.add_option("--steps", steps, "timed steps")->capture_default_str();
  app.add_option("--threads", threads, "torch threads")->capture_default_str();
  app.add_option("--warmup", warmup, "untimed steps first")->capture_default_str();
  app.add_option("--precision", precision, "policy arithmetic: fp32, bf16 or auto")
      ->capture_default_str();
  return cli::runTool(
      app, argc, argv,
      [&] {
        if (checkpoint_opt->count() == config_opt->count())
          throw cli::UsageError("give one of --checkpoint and --config");
        if (steps < 1) throw cli::UsageError("--steps must be >= 1");

        const fs::path demo_path(demo_bag);
        DatasetLoadOptions o;
        o.only_files = {demo_path.filename().string()};
        const DemoDataset demo = DemoDataset::load(
            demo_path.has_parent_path() ? demo_path.parent_path().string() : ".", o);

        fs::path tmp;
        if (checkpoint.empty()) {
          ExperimentConfig config = loadExperimentConfig(config_path);
          for (const auto& s : overrides) applyOverride(config, s);
          config.threads = threads > 0 ? threads : config.threads;
          tmp = fs::temp_directory_path() / ("ssosil_policy_bench_" + std::to_string(::getpid()));
          checkpoint = makeCheckpoint(config, demo, tmp.string());
        }

        PolicyRunnerConfig rc;
        rc.checkpoint = checkpoint;
        rc.threads = threads;
        rc.precision = precision;
        PolicyRunner runner(rc);
        runner.setDemoFromBag(demo_path.string());
        BareModel bare(checkpoint, runner.embedding(), resolvePrecision(precision, "--precision"));
        const int w = demo.imageWidth(), h = demo.imageHeight();
        const int frames = demo.episode(0).num_frames;

        std::vector<double> act_ms, fwd_ms;
        act_ms.reserve(steps);
        fwd_ms.reserve(steps);
        int t = 0;
        for (int i = 0; i < warmup + steps; ++i) {
          if (t == frames) {
            runner.resetEpisode();
            t = 0;
          }
          const auto t0 = Clock::now();
          const PolicyAction a = runner.act(demo.frame(0, t), w, h);
          const auto t1 = Clock::now();
          if (!a) throw LearningError("act failed: " + a.error);
          bare.forward();
          const auto t2 = Clock::now();
          ++t;
          if (i < warmup) continue;
          act_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
          fwd_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
        }
        const double a50 = percentile(act_ms, 0.5), a99 = percentile(act_ms, 0.99);
        const double f50 = percentile(fwd_ms, 0.5), f99 = percentile(fwd_ms, 0.99);
        const ExperimentConfig& cfg = runner.trainerConfig();
        std::printf(
            "policy_bench env=%s input=%dx%d model_image=%d frame_stack=%d conv=%s conv_film=%d "
            "threads=%d precision=%s steps=%d\n"
            "  act (image->action): p50 %.3f ms  p99 %.3f ms\n"
            "  bare forward:        p50 %.3f ms  p99 %.3f ms\n"
            "  overhead act/forward: p50 %.2fx  p99 %.2fx   (goal: act p99 <= 2 ms, overhead <= "
            "1.3x)\n",
            runner.env().c_str(), w, h, runner.modelImageSize(), runner.frameStack(),
            [&] {
              std::string s;
              for (std::size_t i = 0; i < cfg.model.conv_channels.size(); ++i)
                s += (i ? "-" : "") + std::to_string(cfg.model.conv_channels[i]);
              return s;
            }()
                .c_str(),
            cfg.model.conv_film ? 1 : 0, runner.numThreads(), precision.c_str(), steps, a50, a99,
            f50, f99, a50 / f50, a99 / f99);
        if (!tmp.empty()) fs::remove_all(tmp);
        return 0;
      },
      2);
}
