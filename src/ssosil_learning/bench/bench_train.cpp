// bench_train: training throughput of the C++ trainer on an in-memory synthetic dataset
// (bench_train --help).
#include <torch/csrc/autograd/profiler_legacy.h>
#include <torch/script.h>
#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "tool_cli.h"

namespace {

namespace fs = std::filesystem;
using namespace ssosil_learning;
using Clock = std::chrono::steady_clock;

const char* DESCRIPTION =
    "Training throughput of the C++ trainer. Builds a Trainer from a trainer config on an\n"
    "in-memory synthetic dataset of the config's env and image size (random frames and\n"
    "actions; pinpad demos get a status-bar change at --press so the compositional encoder\n"
    "sees its two segments) and times Trainer::step() -- the exact step train runs: batch\n"
    "sampling and tensor building, embedding pass, policy pass, imitation + InfoNCE losses,\n"
    "backward, gradient clipping, Adam. No ROS, no files besides a temporary checkpoint used\n"
    "to count the model's parameters. Prints key=value lines (bench/train_bench.sh reads\n"
    "them; bench/train_bench.py mirrors the model in PyTorch and compares against\n"
    "--dump-params).\n";

struct EnvShape {
  int num_tasks;
  int default_image;
  int action_dim;
  bool discrete;
  int default_frames;
};

EnvShape envShape(const std::string& env) {
  if (env == "pointmass") return {10, 64, 2, false, 51};  // 50-step demos (bags/pointmass)
  if (env == "pinpad") return {30, 16, 1, true, 19};      // mean 18.2 steps (bags/pinpad)
  throw ConfigError("bench_train: env '" + env + "' unknown (pointmass or pinpad)");
}

// Random frames and actions; every labelled. Pinpad demos: the bottom status_rows rows are 0
// before frame `press`, 255 from it on (the first "pad press").
struct SyntheticData {
  std::shared_ptr<DemoDataset> dataset;
  LabelSet labels;
};

SyntheticData makeData(const ExperimentConfig& cfg, const EnvShape& env, int size, int frames,
                       int press, int demos_per_task) {
  std::mt19937 rng(cfg.seed + 12345u);
  std::uniform_int_distribution<int> pixel(0, 255);
  std::uniform_real_distribution<float> action(-1.0f, 1.0f);
  std::uniform_int_distribution<int> cls(0, 4);
  const std::size_t fb = static_cast<std::size_t>(size) * size * 3;
  const int status_rows = env.discrete ? std::max(0, cfg.model.status_rows) : 0;
  SyntheticData out;
  out.labels.env = cfg.env;
  std::vector<DemoEpisode> episodes;
  std::vector<std::uint8_t> pixels;
  std::vector<float> actions;
  for (int task = 0; task < env.num_tasks; ++task) {
    for (int d = 0; d < demos_per_task; ++d) {
      DemoEpisode ep;
      char name[48];
      std::snprintf(name, sizeof(name), "synthetic_task%02d_%03d.bag", task, d);
      ep.file = name;
      ep.seed = static_cast<std::uint32_t>(episodes.size());
      ep.num_frames = frames;
      for (int t = 0; t < frames; ++t) {
        const std::size_t base = pixels.size();
        pixels.resize(base + fb);
        for (std::size_t i = 0; i < fb; ++i)
          pixels[base + i] = static_cast<std::uint8_t>(pixel(rng));
        if (status_rows > 0) {
          const std::size_t off = static_cast<std::size_t>(size - status_rows) * size * 3;
          std::fill(pixels.begin() + base + off, pixels.begin() + base + fb,
                    static_cast<std::uint8_t>(t < press ? 0 : 255));
        }
      }
      for (int t = 0; t + 1 < frames; ++t) {
        if (env.discrete) {
          actions.push_back(static_cast<float>(cls(rng)));
        } else {
          for (int a = 0; a < env.action_dim; ++a) actions.push_back(action(rng));
        }
      }
      out.labels.labelled.push_back({ep.file, task});
      episodes.push_back(ep);
    }
  }
  out.dataset = std::make_shared<DemoDataset>(
      DemoDataset::fromMemory(cfg.env, size, size, env.action_dim, env.discrete,
                              std::move(episodes), std::move(pixels), std::move(actions)));
  return out;
}

// Tokens per demo in each segment, by the rules of TensorBuilder::tokenFrames (all synthetic
// demos have the same length and press frame, so every demo has the same counts).
std::vector<int> tokensPerDemo(const ModelConfig& m, const DemoDataset& ds) {
  const int n = ds.episode(0).num_frames;
  const auto spaced = [&](int count) {
    return m.max_demo_frames <= 0 || count <= m.max_demo_frames ? count : m.max_demo_frames;
  };
  if (m.demo_encoder == "final_frame") return {1};
  if (m.demo_encoder == "transformer") return {spaced(n)};
  return {spaced(firstStatusChange(ds, 0, m.status_rows) + 1), 1};
}

// Forward multiply-accumulates of one training step, from the layer shapes.
struct MacCount {
  double conv = 0;       // convolutions (both CNN passes)
  double linear = 0;     // linear layers (CNN fc, FiLM, demo encoder, policy, projection)
  double attention = 0;  // q k^T and attn v matmuls, InfoNCE similarity matmuls
  double total() const { return conv + linear + attention; }
};

MacCount countMacs(const ExperimentConfig& cfg, int image_size, int out_dim,
                   const std::vector<int>& tokens, std::int64_t batch, std::int64_t ssl_n) {
  const ModelConfig& m = cfg.model;
  MacCount c;
  const std::int64_t demos = batch + 2 * ssl_n;  // rows of the embedding pass
  std::int64_t embed_images = 0;
  for (int t : tokens) embed_images += demos * t;
  const std::int64_t states = batch * cfg.optim.samples_per_pair;
  const std::int64_t cnn_images = embed_images + states;

  // CNN: 3x3 convs, padding 1.
  int in = 3 * m.frame_stack;
  int side = image_size;
  const int first_film = static_cast<int>(m.conv_channels.size()) - 3;
  for (std::size_t i = 0; i < m.conv_channels.size(); ++i) {
    const int out = m.conv_channels[i];
    side = (side + 2 - 3) / m.conv_strides[i] + 1;
    c.conv += static_cast<double>(cnn_images) * side * side * out * in * 9;
    if (m.conv_film && static_cast<int>(i) >= first_film)
      c.linear += static_cast<double>(states) * m.embedding_dim * 2 * out;  // policy pass only
    in = out;
  }
  c.linear += static_cast<double>(cnn_images) * in * side * side * m.feature_dim;  // fc

  // Demo encoder.
  if (m.demo_encoder == "final_frame") {
    c.linear += static_cast<double>(demos) * m.feature_dim * m.embedding_dim;
  } else {
    const double d = m.d_model;
    const int segments = static_cast<int>(tokens.size());
    for (int t : tokens) {
      const double rows = static_cast<double>(demos);
      const double len = t + 1;  // class token + frame tokens (all demos equally long)
      c.linear += rows * t * m.feature_dim * d;  // in_proj
      for (int l = 0; l < m.transformer_layers; ++l) {
        c.linear += rows * len * (3 * d * d + d * d + 2 * d * 2 * d);  // qkv, out, ffn
        c.attention += rows * 2 * len * len * d;                       // q k^T, attn v
      }
      c.linear += rows * d * (m.embedding_dim / segments);  // head
    }
  }
  // Policy MLP.
  c.linear += static_cast<double>(states) *
              (m.feature_dim * m.hidden +
               m.film_blocks * (m.hidden * m.hidden + m.embedding_dim * 2.0 * m.hidden) +
               m.hidden * out_dim);
  // Losses.
  if (cfg.loss.contrastive_weight > 0)
    c.attention += static_cast<double>(batch) * batch * m.embedding_dim;
  if (ssl_n > 0) {
    c.linear += 2.0 * ssl_n * m.embedding_dim * m.embedding_dim;  // projection
    c.attention += 4.0 * ssl_n * ssl_n * m.embedding_dim;
  }
  return c;
}

std::string joinInts(const std::vector<int>& v) {
  std::ostringstream os;
  for (std::size_t i = 0; i < v.size(); ++i) os << (i ? "," : "") << v[i];
  return os.str();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Parameters of the Trainer's own model, from a checkpoint of it (step 0); with `dump_path`
// also written as "name shape..." lines.
struct ParamCount {
  std::int64_t total = 0;
  std::map<std::string, std::int64_t> per_module;
};

ParamCount countParams(Trainer& trainer, const std::string& dump_path) {
  const fs::path tmp =
      fs::temp_directory_path() / ("ssosil_bench_train_" + std::to_string(::getpid()));
  ParamCount count;
  const std::string dir = trainer.saveCheckpoint(tmp.string());
  auto module = torch::jit::load((fs::path(dir) / "model.pt").string());
  std::ofstream dump;
  if (!dump_path.empty()) dump.open(dump_path);
  for (const auto& p : module.named_parameters(/*recurse=*/true)) {
    count.total += p.value.numel();
    count.per_module[p.name.substr(0, p.name.find('.'))] += p.value.numel();
    if (dump.is_open()) {
      dump << p.name;
      for (auto s : p.value.sizes()) dump << " " << s;
      dump << "\n";
    }
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);
  return count;
}

// `warmup` untimed steps, then `steps` timed ones.
struct TimedSteps {
  double seconds = 0.0;
  std::vector<double> step_seconds;
  double last_loss = 0.0;
};

TimedSteps timeSteps(Trainer& trainer, int warmup, int steps) {
  for (int i = 0; i < warmup; ++i) trainer.step();
  TimedSteps out;
  out.step_seconds.reserve(steps);
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    const auto s0 = Clock::now();
    const StepMetrics m = trainer.step();
    out.step_seconds.push_back(std::chrono::duration<double>(Clock::now() - s0).count());
    out.last_loss = m.total_loss;
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(DESCRIPTION, "bench_train");
  std::string config_path, dump_params;
  std::vector<std::string> overrides;
  int steps = 100, warmup = 10, threads = 2, batch_size = 0, demo_frames = 0, press_frame = 0;
  int demos_per_task = 4;
  app.add_option("--config", config_path, "trainer config (YAML)")->required();
  cli::addOverrides(app, overrides);
  app.add_option("--steps", steps, "timed steps")->capture_default_str();
  app.add_option("--warmup", warmup, "untimed steps first")->capture_default_str();
  app.add_option("--threads", threads, "torch threads")->capture_default_str();
  CLI::Option* batch_opt =
      app.add_option("--batch", batch_size, "optim.batch_size override (after --set)");
  CLI::Option* frames_opt = app.add_option("--demo-frames", demo_frames,
                                           "frames per synthetic demo (default: pointmass 51, "
                                           "pinpad 19)");
  CLI::Option* press_opt = app.add_option(
      "--press", press_frame, "pinpad: frame of the first status-bar change (default frames/2)");
  app.add_option("--demos-per-task", demos_per_task, "labelled synthetic demos per task")
      ->capture_default_str();
  app.add_option("--dump-params", dump_params, "write 'name shape...' of every model parameter");
  std::string profile;
  app.add_option("--profile", profile,
                 "write a Chrome trace of the timed steps' torch ops (chrome://tracing)");
  return cli::runTool(
      app, argc, argv,
      [&] {
        if (steps < 1 || warmup < 0 || threads < 1)
          throw cli::UsageError("need --steps >= 1, --warmup >= 0, --threads >= 1");

        ExperimentConfig cfg = loadExperimentConfig(config_path);
        for (const auto& s : overrides) applyOverride(cfg, s);
        if (batch_opt->count()) cfg.optim.batch_size = batch_size;
        cfg.threads = threads;
        cfg.device = "cpu";
        cfg.run_dir.clear();  // no metrics, checkpoints or plots
        cfg.resume = false;
        cfg.plot_script = "none";
        cfg.steps = warmup + steps;
        cfg.validate();

        const EnvShape env = envShape(cfg.env);
        const int size = cfg.model.image_size > 0 ? cfg.model.image_size : env.default_image;
        const int frames = frames_opt->count() ? demo_frames : env.default_frames;
        const int press = press_opt->count() ? press_frame : frames / 2;
        if (frames < 2 || press < 1 || press >= frames || demos_per_task < 2)
          throw cli::UsageError(
              "need --demo-frames >= 2, 1 <= --press < frames, --demos-per-task >= 2");

        const SyntheticData data = makeData(cfg, env, size, frames, press, demos_per_task);
        TrainerHooks hooks;
        hooks.log = [](const std::string& msg) { std::cerr << msg << "\n"; };
        Trainer trainer(cfg, data.dataset, data.labels, hooks);

        const ParamCount params = countParams(trainer, dump_params);

        const std::vector<int> tokens = tokensPerDemo(cfg.model, *data.dataset);
        const std::int64_t batch = cfg.optim.batch_size;
        const std::int64_t ssl_n =
            cfg.loss.self_supervised_weight > 0
                ? std::min<std::int64_t>(cfg.optim.ssl_batch_size, data.dataset->numEpisodes())
                : 0;
        const int out_dim = env.discrete ? data.dataset->numActionClasses() : env.action_dim;
        const MacCount macs = countMacs(cfg, size, out_dim, tokens, batch, ssl_n);
        const double flops_fwd = 2.0 * macs.total();
        const double flops_step = 3.0 * flops_fwd;  // forward + backward (~2x forward)

        std::unique_ptr<torch::autograd::profiler::RecordProfile> recording;
        if (!profile.empty())
          recording = std::make_unique<torch::autograd::profiler::RecordProfile>(profile);
        const TimedSteps timed = timeSteps(trainer, warmup, steps);
        recording.reset();  // writes the trace
        const double seconds = timed.seconds;
        const std::vector<double>& step_s = timed.step_seconds;
        const double it_per_s = steps / seconds;
        const double samples_per_s = it_per_s * batch;

        std::int64_t embed_images = 0;
        for (int t : tokens) embed_images += (batch + 2 * ssl_n) * t;
        std::cout.precision(10);
        std::cout << "impl=cxx\n"
                  << "env=" << cfg.env << "\n"
                  << "config=" << config_path << "\n"
                  << "torch_threads=" << torch::get_num_threads() << "\n"
                  << "batch=" << batch << "\n"
                  << "image_size=" << size << "\n"
                  << "frame_stack=" << cfg.model.frame_stack << "\n"
                  << "demo_encoder=" << cfg.model.demo_encoder << "\n"
                  << "conv_film=" << (cfg.model.conv_film ? 1 : 0) << "\n"
                  << "demo_frames=" << frames << "\n"
                  << "press=" << press << "\n"
                  << "demos_per_task=" << demos_per_task << "\n"
                  << "demo_tokens=" << joinInts(tokens) << "\n"
                  << "embed_images=" << embed_images << "\n"
                  << "policy_images=" << batch * cfg.optim.samples_per_pair << "\n"
                  << "ssl_demos=" << ssl_n << "\n"
                  << "params=" << params.total << "\n";
        for (const auto& [name, n] : params.per_module)
          std::cout << "params_" << name << "=" << n << "\n";
        std::cout << "macs_fwd_conv=" << macs.conv << "\n"
                  << "macs_fwd_linear=" << macs.linear << "\n"
                  << "macs_fwd_attention=" << macs.attention << "\n"
                  << "flops_fwd=" << flops_fwd << "\n"
                  << "flops_step=" << flops_step << "\n"
                  << "warmup=" << warmup << "\n"
                  << "steps=" << steps << "\n"
                  << "seconds=" << seconds << "\n"
                  << "median_step_ms=" << 1e3 * median(step_s) << "\n"
                  << "min_step_ms=" << 1e3 * *std::min_element(step_s.begin(), step_s.end()) << "\n"
                  << "it_per_s=" << it_per_s << "\n"
                  << "samples_per_s=" << samples_per_s << "\n"
                  << "gflops=" << flops_step * it_per_s / 1e9 << "\n"
                  << "last_loss=" << timed.last_loss << "\n";
        return 0;
      },
      2);
}
