// policy_bench: latency of the one-shot policy, image -> action (PolicyRunner::act: resize,
// frame stack, tensor, forward, clip), beside the bare model forward pass on the same state
// in the same run (interleaved, so both see the same machine load). No ROS.
//   policy_bench [--checkpoint DIR | --config FILE [--set key=value ...]] --demo BAG
//                [--steps N] [--threads T] [--warmup N]
// Without --checkpoint, an untrained checkpoint of --config's model is made first (the speed
// of a forward pass does not depend on the weights).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_args.h"
#include "ssosil_learning/demo_dataset.h"
#include "ssosil_learning/errors.h"
#include "ssosil_learning/labels.h"
#include "ssosil_learning/policy_runner.h"
#include "ssosil_learning/trainer.h"
#include "ssosil_learning/trainer_config.h"

namespace {

namespace fs = std::filesystem;
using namespace ssosil_learning;
using Clock = std::chrono::steady_clock;

const char* USAGE =
    "usage: policy_bench --demo BAG [--checkpoint DIR | --config FILE] [--set key=value ...]\n"
    "                    [--steps N] [--threads T] [--warmup N]\n"
    "\n"
    "Times PolicyRunner::act (image -> action) and the bare model forward pass, interleaved,\n"
    "over N steps (default 2000) of the demo's frames replayed as observations.\n"
    "  --checkpoint DIR  a trained checkpoint or run dir\n"
    "  --config FILE     trainer YAML; an untrained checkpoint of its model is made in a temp dir\n"
    "  --set k=v         config overrides (with --config), e.g. model.image_size=64\n"
    "  --threads T       torch threads (default 1)\n";

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

// An untrained checkpoint of `config`'s model for `demo`'s env and image size: one step of
// the trainer on a two-episode dataset copied from the demo.
std::string makeCheckpoint(TrainerConfig config, const DemoDataset& demo, const std::string& dir) {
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
  for (int t = 1; t < numTasksForEnv(demo.env()); ++t) labels.held_out_tasks.push_back(t);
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

}  // namespace

int main(int argc, char** argv) {
  try {
    // --set may repeat: collect it before the generic parser sees the last one only.
    std::vector<std::string> overrides;
    std::vector<char*> rest = {argv[0]};
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--set" && i + 1 < argc) {
        overrides.push_back(argv[++i]);
      } else if (a.rfind("--set=", 0) == 0) {
        overrides.push_back(a.substr(6));
      } else {
        rest.push_back(argv[i]);
      }
    }
    const cli::Args args =
        cli::parseArgs(static_cast<int>(rest.size()), rest.data(),
                       {"checkpoint", "config", "demo", "steps", "threads", "warmup"}, {});
    if (args.help) {
      std::cout << USAGE;
      return 0;
    }
    if (!args.has("demo")) throw cli::UsageError("--demo is required");
    if (args.has("checkpoint") == args.has("config"))
      throw cli::UsageError("give one of --checkpoint and --config");
    const int steps = static_cast<int>(cli::toLong("steps", args.get("steps", "2000")));
    const int threads = static_cast<int>(cli::toLong("threads", args.get("threads", "1")));
    const int warmup = static_cast<int>(cli::toLong("warmup", args.get("warmup", "50")));
    if (steps < 1) throw cli::UsageError("--steps must be >= 1");

    const fs::path demo_path(args.get("demo", ""));
    DatasetLoadOptions o;
    o.only_files = {demo_path.filename().string()};
    const DemoDataset demo =
        DemoDataset::load(demo_path.has_parent_path() ? demo_path.parent_path().string() : ".", o);

    std::string checkpoint = args.get("checkpoint", "");
    fs::path tmp;
    if (checkpoint.empty()) {
      TrainerConfig config = loadTrainerConfig(args.get("config", ""));
      for (const auto& s : overrides) applyOverride(config, s);
      config.threads = threads > 0 ? threads : config.threads;
      tmp = fs::temp_directory_path() / ("ssosil_policy_bench_" + std::to_string(::getpid()));
      checkpoint = makeCheckpoint(config, demo, tmp.string());
    }

    PolicyRunnerConfig rc;
    rc.checkpoint = checkpoint;
    rc.threads = threads;
    PolicyRunner runner(rc);
    runner.setDemoFromBag(demo_path.string());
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
      runner.forwardOnly();
      const auto t2 = Clock::now();
      ++t;
      if (i < warmup) continue;
      act_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      fwd_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    }
    const double a50 = percentile(act_ms, 0.5), a99 = percentile(act_ms, 0.99);
    const double f50 = percentile(fwd_ms, 0.5), f99 = percentile(fwd_ms, 0.99);
    const TrainerConfig& cfg = runner.trainerConfig();
    std::printf(
        "policy_bench env=%s input=%dx%d model_image=%d frame_stack=%d conv=%s conv_film=%d "
        "threads=%d steps=%d\n"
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
        cfg.model.conv_film ? 1 : 0, runner.numThreads(), steps, a50, a99, f50, f99, a50 / f50,
        a99 / f99);
    if (!tmp.empty()) fs::remove_all(tmp);
    return 0;
  } catch (const cli::UsageError& e) {
    std::cerr << "policy_bench: " << e.what() << "\n" << USAGE;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "policy_bench: " << e.what() << "\n";
    return 1;
  }
}
