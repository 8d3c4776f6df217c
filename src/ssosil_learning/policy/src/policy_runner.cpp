#include "ssosil_learning/policy/policy_runner.h"

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <tuple>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/data/ground_truth.h"
#include "ssosil_learning/model/batch_tensors.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/util/process_heap.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

std::string shapeText(const at::IntArrayRef& s) {
  std::ostringstream os;
  os << "[";
  for (std::size_t i = 0; i < s.size(); ++i) os << (i ? ", " : "") << s[i];
  os << "]";
  return os.str();
}

// The first model key whose value differs, for "other architecture" messages.
std::string firstModelDifference(const ModelConfig& a, const ModelConfig& b) {
  auto list = [](const std::vector<int>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
    return s + "]";
  };
  auto num = [](int v) { return std::to_string(v); };
  const std::vector<std::tuple<const char*, std::string, std::string>> fields = {
      {"frame_stack", num(a.frame_stack), num(b.frame_stack)},
      {"image_size", num(a.image_size), num(b.image_size)},
      {"conv_channels", list(a.conv_channels), list(b.conv_channels)},
      {"conv_strides", list(a.conv_strides), list(b.conv_strides)},
      {"feature_dim", num(a.feature_dim), num(b.feature_dim)},
      {"embedding_dim", num(a.embedding_dim), num(b.embedding_dim)},
      {"hidden", num(a.hidden), num(b.hidden)},
      {"film_blocks", num(a.film_blocks), num(b.film_blocks)},
      {"conv_film", num(a.conv_film), num(b.conv_film)},
      {"demo_encoder", a.demo_encoder, b.demo_encoder},
      {"transformer_layers", num(a.transformer_layers), num(b.transformer_layers)},
      {"transformer_heads", num(a.transformer_heads), num(b.transformer_heads)},
      {"d_model", num(a.d_model), num(b.d_model)},
      {"max_demo_frames", num(a.max_demo_frames), num(b.max_demo_frames)},
      {"status_rows", num(a.status_rows), num(b.status_rows)}};
  for (const auto& [name, va, vb] : fields)
    if (va != vb) return std::string("model.") + name + ": " + va + " vs " + vb;
  return "model section";
}

// OpenMP's thread count is a per-thread setting: threads the caller created (a ROS
// spinner) start with the default, so each thread applies torch's count once.
void initTorchThreadsOnce() {
  thread_local bool done = false;
  if (!done) {
    at::init_num_threads();
    done = true;
  }
}

}  // namespace

void PolicyRunnerConfig::validate() const {
  if (checkpoint.empty()) throw ConfigError("policy: checkpoint is unset");
  if (threads < 0)
    throw ConfigError("policy: threads must be >= 0, got " + std::to_string(threads));
  if (precision != "fp32" && precision != "bf16" && precision != "auto")
    throw ConfigError("policy: precision must be fp32, bf16 or auto, got '" + precision + "'");
  if (image_width < 0 || image_height < 0 || (image_width == 0) != (image_height == 0))
    throw ConfigError("policy: image_width and image_height must both be > 0 or both 0");
}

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

  void load() {
    std::error_code ec;
    dir = resolveCheckpoint(config.checkpoint);
    meta = readCheckpointMeta(dir);
    if (!config.env.empty() && meta.config.env != config.env)
      throw CheckpointError("checkpoint " + dir + " was trained for env '" + meta.config.env +
                            "', this policy drives '" + config.env + "'");
    model_config = meta.config.model;
    // The run's config.yaml, when the checkpoint sits in a run dir: its architecture must
    // be the checkpoint's (a run dir reused with another model would mean another model).
    const fs::path run_config = fs::path(dir).parent_path() / RUN_CONFIG_FILE;
    if (fs::exists(run_config, ec)) {
      ExperimentConfig run;
      try {
        run = loadExperimentConfig(run_config.string());
      } catch (const LearningError& e) {
        throw CheckpointError("checkpoint " + dir + ": unreadable " + run_config.string() + ": " +
                              e.what());
      }
      if (run.env != meta.config.env)
        throw CheckpointError("checkpoint " + dir + ": " + run_config.string() + " is for env '" +
                              run.env + "', meta.yaml for '" + meta.config.env + "'");
      if (run.model != meta.config.model)
        throw CheckpointError("checkpoint " + dir + ": " + run_config.string() +
                              " describes another architecture than its meta.yaml (" +
                              firstModelDifference(run.model, meta.config.model) + ")");
    }
    const ModelIo& io = meta.io;
    if (io.image_size <= 0 || (io.discrete && io.num_classes <= 1) ||
        (!io.discrete && io.action_dim <= 0))
      throw CheckpointError("checkpoint " + dir + ": meta.yaml io section is invalid");
    try {
      model = OneShotModel(model_config, io);
    } catch (const ConfigError& e) {
      throw CheckpointError("checkpoint " + dir + ": " + e.what());
    }
    // torch::load replaces each tensor by name without comparing shapes: compare them here,
    // so a model.pt of another architecture is refused now rather than failing in forward.
    std::vector<std::pair<std::string, std::vector<std::int64_t>>> expected;
    for (const auto& p : model->named_parameters())
      expected.emplace_back(p.key(), p.value().sizes().vec());
    for (const auto& b : model->named_buffers())
      expected.emplace_back(b.key(), b.value().sizes().vec());
    loadModelState(dir, model);
    std::size_t i = 0;
    for (const auto& p : model->named_parameters()) {
      if (p.value().sizes().vec() != expected[i].second)
        throw CheckpointError("checkpoint " + dir +
                              ": model.pt does not fit the architecture of "
                              "its config: '" +
                              p.key() + "' is " + shapeText(p.value().sizes()) +
                              ", the config makes " + shapeText(expected[i].second));
      ++i;
    }
    for (const auto& b : model->named_buffers()) {
      if (b.value().sizes().vec() != expected[i].second)
        throw CheckpointError("checkpoint " + dir + ": model.pt buffer '" + b.key() +
                              "' has shape " + shapeText(b.value().sizes()) + ", expected " +
                              shapeText(expected[i].second));
      ++i;
    }
    model->to(torch::kCPU);
    model->eval();
    model->setPrecision(resolvePrecision(config.precision, "policy: precision"));
    image_size = io.image_size;
    stack = model_config.frame_stack;
    frames.assign(static_cast<std::size_t>(stack) * image_size * image_size * 3, 0);
    input_w = config.image_width;
    input_h = config.image_height;
  }

  std::size_t slotBytes() const { return static_cast<std::size_t>(image_size) * image_size * 3; }

  // [1, 3k, S, S] float in [0, 1] from the stack slots: the channels TensorBuilder::gather
  // gives training states (3 * frame + rgb, oldest frame first).
  torch::Tensor stateTensor() {
    auto raw =
        torch::from_blob(frames.data(), {1, stack, image_size, image_size, 3}, torch::kUInt8);
    return raw.permute({0, 1, 4, 2, 3})
        .reshape({1, 3 * stack, image_size, image_size})
        .to(torch::kFloat)
        .div_(255.0);
  }

  torch::Tensor forward(const torch::Tensor& state) {
    torch::NoGradGuard no_grad;
    return model->act(state, z);
  }

  // z of one demo (source set), checked as PolicyRunner::setDemo documents.
  std::vector<float> embedOne(const RecordedDemo& demo) {
    const std::string& src = demo.source;
    // A demo without episode info (a camera bag, frames played without it) names no env:
    // its frames are taken as this checkpoint's.
    if (!demo.env.empty() && demo.env != meta.config.env)
      throw DemoError("demo " + src + " is a '" + demo.env + "' demo, the checkpoint is for '" +
                      meta.config.env + "'");
    if (demo.num_frames <= 0) throw DemoError("demo " + src + " is empty (no frames)");
    if (demo.width <= 0 || demo.height <= 0)
      throw DemoError("demo " + src + ": image size " + sizeText(demo.width, demo.height));
    const std::size_t fb = static_cast<std::size_t>(demo.width) * demo.height * 3;
    if (demo.frames.size() != fb * static_cast<std::size_t>(demo.num_frames))
      throw DemoError("demo " + src + ": " + std::to_string(demo.frames.size()) +
                      " frame bytes for " + std::to_string(demo.num_frames) + " frames of " +
                      sizeText(demo.width, demo.height));
    if (demo.expected_frames >= 0 && demo.num_frames < demo.expected_frames)
      throw DemoError("demo " + src + " is truncated: " + std::to_string(demo.num_frames) + " of " +
                      std::to_string(demo.expected_frames) + " frames (its episode info says " +
                      std::to_string(demo.expected_frames - 1) + " steps)");
    if (demo.expected_frames >= 0 && demo.num_frames > demo.expected_frames)
      throw DemoError("demo " + src + ": " + std::to_string(demo.num_frames) +
                      " frames, its episode info says " + std::to_string(demo.expected_frames) +
                      " (frames of more than one episode?)");
    if (demo.num_frames < 2)
      throw DemoError("demo " + src + " has a single frame: an episode needs at least one step");
    // Frames are resized to the model's (square) size like observations, so only the shape
    // must agree: a frame of another aspect ratio would be distorted.
    if (demo.width != demo.height)
      throw DemoError("demo " + src + " has " + sizeText(demo.width, demo.height) +
                      " images, the model takes square frames (" +
                      sizeText(image_size, image_size) + "): another aspect ratio");

    // One-episode dataset through the trainer's own path: FrameStore (INTER_AREA resize to
    // the model's size) and TensorBuilder (tokens per the demo encoder).
    initTorchThreadsOnce();
    std::vector<float> z_new;
    try {
      DemoEpisode ep;
      ep.file = "demo.bag";
      ep.seed = demo.seed;
      ep.num_frames = demo.num_frames;
      const int a_dim = meta.io.discrete ? 1 : meta.io.action_dim;
      const std::size_t n_actions = static_cast<std::size_t>(demo.num_frames - 1) * a_dim;
      const DemoDataset ds =
          DemoDataset::fromMemory(meta.config.env, demo.width, demo.height, a_dim, meta.io.discrete,
                                  {ep}, demo.frames, std::vector<float>(n_actions, 0.0f));
      if (model_config.conditioning == "task") {
        if (demo.task_id < 0 || demo.task_id >= meta.io.num_tasks)
          throw DataError("the oracle checkpoint needs the demo's true task (0.." +
                          std::to_string(meta.io.num_tasks - 1) + "), it has " +
                          std::to_string(demo.task_id));
        torch::NoGradGuard no_grad;
        model->eval();
        const auto zt =
            model->embedTasks(torch::tensor({static_cast<int64_t>(demo.task_id)}, torch::kLong))
                .contiguous();
        z_new.assign(zt.data_ptr<float>(), zt.data_ptr<float>() + zt.numel());
      } else {
        const FrameStore store(ds, image_size);
        const TensorBuilder builder(store, model_config);
        z_new = embedEpisodes(model, builder, {0}, torch::Device(torch::kCPU));
      }
    } catch (const LearningError& e) {
      throw DemoError("demo " + src + ": " + e.what());
    } catch (const c10::Error& e) {
      throw DemoError("demo " + src + ": cannot embed: " + e.what_without_backtrace());
    }
    for (float v : z_new)
      if (!std::isfinite(v)) throw DemoError("demo " + src + ": its embedding is not finite");

    return z_new;
  }

  // The demos of one conditioning, duplicates dropped; throws DemoError for an empty list
  // or demos recorded for different tasks.
  static std::vector<RecordedDemo> oneTaskDemos(std::vector<RecordedDemo> demos) {
    if (demos.empty()) throw DemoError("no demo to condition on (an empty list)");
    std::vector<RecordedDemo> unique;
    for (auto& d : demos) {
      if (d.source.empty()) d.source = "in-memory demo";
      bool seen_before = false;
      for (const auto& u : unique)
        seen_before =
            seen_before || (u.width == d.width && u.height == d.height && u.frames == d.frames);
      if (!seen_before) unique.push_back(std::move(d));
    }
    const auto taskText = [](const RecordedDemo& d) {
      return d.task_name.empty() ? "task " + std::to_string(d.task_id) : "task " + d.task_name;
    };
    for (std::size_t i = 0; i < unique.size(); ++i)
      for (std::size_t j = i + 1; j < unique.size(); ++j) {
        const auto& a = unique[i];
        const auto& b = unique[j];
        const bool differ = !a.task_name.empty() && !b.task_name.empty()
                                ? a.task_name != b.task_name
                                : a.task_id >= 0 && b.task_id >= 0 && a.task_id != b.task_id;
        if (differ)
          throw DemoError("demos " + a.source + " (" + taskText(a) + ") and " + b.source + " (" +
                          taskText(b) +
                          ") show different tasks: one conditioning takes demos "
                          "of one task");
      }
    return unique;
  }

  DemoSummary summaryOf(const RecordedDemo& demo) const {
    DemoSummary s;
    s.source = demo.source;
    s.env = meta.config.env;
    s.task_id = demo.task_id;
    s.task_name = demo.task_name;
    s.seed = demo.seed;
    s.num_frames = demo.num_frames;
    s.width = demo.width;
    s.height = demo.height;
    s.verified = demo.verified;
    return s;
  }

  DemoSummary condition(std::vector<RecordedDemo> demos) {
    demos = oneTaskDemos(std::move(demos));
    std::vector<float> z_new;
    for (const auto& d : demos) {
      const auto zi = embedOne(d);
      if (z_new.empty()) {
        z_new = zi;
      } else {
        for (std::size_t k = 0; k < z_new.size(); ++k) z_new[k] += zi[k];
      }
    }
    DemoSummary s = summaryOf(demos[0]);
    if (demos.size() > 1) {
      // Back to unit length, as every z in training was.
      double norm = 0;
      for (float v : z_new) norm += static_cast<double>(v) * v;
      norm = std::sqrt(norm);
      if (!(norm > 1e-6)) throw DemoError("the demos' embeddings cancel out: no direction left");
      for (float& v : z_new) v = static_cast<float>(v / norm);
      s.source = std::to_string(demos.size()) + " demos (";
      s.num_frames = 0;
      for (std::size_t i = 0; i < demos.size(); ++i) {
        s.parts.push_back(summaryOf(demos[i]));
        s.source += (i ? ", " : "") + demos[i].source;
        s.num_frames += demos[i].num_frames;
        s.verified = s.verified && demos[i].verified;
      }
      s.source += ")";
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      z = torch::from_blob(z_new.data(), {1, static_cast<int64_t>(z_new.size())}, torch::kFloat)
              .clone();
      z_values = std::move(z_new);
      summary = s;
      recordings = std::move(demos);
      conditioned = true;
      if (config.warm_up) {
        forward(torch::zeros({1, 3 * stack, image_size, image_size}));
      }
    }
    return s;
  }
};

PolicyRunner::PolicyRunner(const PolicyRunnerConfig& config) : impl_(std::make_unique<Impl>()) {
  config.validate();
  impl_->config = config;
  if (config.threads > 0) torch::set_num_threads(config.threads);
  keepFreedHeapMemory();
  impl_->load();
}

PolicyRunner::~PolicyRunner() = default;

namespace {

// A bag read and validated by the dataset loader (PolicyRunner::setDemoFromBag).
RecordedDemo demoFromBag(const std::string& bag_path, const std::string& image_topic) {
  std::error_code ec;
  if (bag_path.empty()) throw DemoError("demo bag path is empty");
  if (!fs::is_regular_file(bag_path, ec))
    throw DemoError("demo bag " + bag_path + " does not exist");
  const fs::path path(bag_path);
  DatasetLoadOptions options;
  options.only_files = {path.filename().string()};
  options.num_threads = 1;
  options.topics.image = image_topic;
  options.require_actions = false;  // frames are all a demo needs
  DemoDataset ds;
  EpisodeTruth truth;
  try {
    ds = DemoDataset::load(path.has_parent_path() ? path.parent_path().string() : ".", options);
    const auto truths = readEpisodeTruth(ds);
    if (!truths.empty()) truth = truths[0];
  } catch (const LearningError& e) {
    throw DemoError(std::string("demo bag refused: ") + e.what());
  }
  if (ds.numEpisodes() != 1) throw DemoError("demo bag " + bag_path + ": no episode");
  RecordedDemo demo;
  const DemoEpisode& ep = ds.episode(0);
  demo.env = ds.env();
  demo.width = ds.imageWidth();
  demo.height = ds.imageHeight();
  demo.num_frames = ep.num_frames;
  demo.expected_frames = ep.num_frames;  // the loader checked images == steps + 1
  demo.frames.assign(ds.frame(0, 0), ds.frame(0, 0) + ds.frameBytes() * ep.num_frames);
  demo.task_id = truth.task_id;
  demo.task_name = truth.task_name;
  demo.seed = ep.seed;
  demo.source = bag_path;
  demo.verified = ep.verified;
  return demo;
}

// Episode `episode` of a loaded dataset; with read_task (the oracle), its true task from the
// bag's episode info.
RecordedDemo demoFromDataset(const DemoDataset& dataset, std::size_t episode, bool read_task) {
  if (episode >= dataset.numEpisodes())
    throw DemoError("demo episode " + std::to_string(episode) + " is not in the dataset (" +
                    std::to_string(dataset.numEpisodes()) + " episodes)");
  const DemoEpisode& ep = dataset.episode(episode);
  RecordedDemo demo;
  demo.env = dataset.env();
  demo.width = dataset.imageWidth();
  demo.height = dataset.imageHeight();
  demo.num_frames = ep.num_frames;
  demo.expected_frames = ep.num_frames;
  try {
    demo.frames.assign(dataset.frame(episode, 0),
                       dataset.frame(episode, 0) + dataset.frameBytes() * ep.num_frames);
  } catch (const DataError& e) {
    throw DemoError(e.what());
  }
  demo.seed = ep.seed;
  demo.source = dataset.dir().empty() ? ep.file : (fs::path(dataset.dir()) / ep.file).string();
  if (read_task && !dataset.dir().empty()) {
    // The oracle is conditioned on the demo's true task, from its bag's episode info.
    try {
      const EpisodeTruth truth = readBagTruth(demo.source);
      demo.task_id = truth.task_id;
      demo.task_name = truth.task_name;
    } catch (const std::exception& e) {
      throw DemoError(std::string("the oracle's demo: ") + e.what());  // names the bag
    }
  }
  return demo;
}

}  // namespace

DemoSummary PolicyRunner::setDemoFromBag(const std::string& bag_path,
                                         const std::string& image_topic) {
  return impl_->condition({demoFromBag(bag_path, image_topic)});
}

DemoSummary PolicyRunner::setDemosFromBags(const std::vector<std::string>& bag_paths,
                                           const std::string& image_topic) {
  std::vector<RecordedDemo> demos;
  for (const auto& p : bag_paths) demos.push_back(demoFromBag(p, image_topic));
  return impl_->condition(std::move(demos));
}

DemoSummary PolicyRunner::setDemo(const DemoDataset& dataset, std::size_t episode) {
  return impl_->condition({demoFromDataset(dataset, episode, isOracle())});
}

DemoSummary PolicyRunner::setDemos(const DemoDataset& dataset,
                                   const std::vector<std::size_t>& episodes) {
  std::vector<RecordedDemo> demos;
  for (auto e : episodes) demos.push_back(demoFromDataset(dataset, e, isOracle()));
  return impl_->condition(std::move(demos));
}

bool PolicyRunner::isOracle() const { return impl_->model_config.conditioning == "task"; }

DemoSummary PolicyRunner::setDemo(const RecordedDemo& demo) { return impl_->condition({demo}); }

DemoSummary PolicyRunner::setDemos(const std::vector<RecordedDemo>& demos) {
  return impl_->condition(demos);
}

void PolicyRunner::resetEpisode() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->seen = 0;
}

PolicyAction PolicyRunner::act(const std::uint8_t* rgb, int w, int h) {
  Impl& im = *impl_;
  PolicyAction out;
  out.discrete = im.meta.io.discrete;
  std::lock_guard<std::mutex> lock(im.mutex);
  if (!im.conditioned) {
    out.error = "not conditioned: set a demo first";
    return out;
  }
  if (!rgb || w <= 0 || h <= 0) {
    out.error = "empty observation";
    return out;
  }
  if (im.input_w > 0 ? (w != im.input_w || h != im.input_h) : w != h) {
    out.error = "observation is " + sizeText(w, h) + ", this policy takes " +
                (im.input_w > 0 ? sizeText(im.input_w, im.input_h) : std::string("square frames"));
    return out;
  }
  initTorchThreadsOnce();
  const std::size_t sb = im.slotBytes();
  const std::uint8_t* frame = rgb;
  if (w != im.image_size || h != im.image_size) {
    // As FrameStore resizes the training frames.
    im.resized.resize(sb);
    const cv::Mat in(h, w, CV_8UC3, const_cast<std::uint8_t*>(rgb));
    cv::Mat resized(im.image_size, im.image_size, CV_8UC3, im.resized.data());
    cv::resize(in, resized, resized.size(), 0, 0, cv::INTER_AREA);
    frame = im.resized.data();
  }
  // Slots hold frames t-k+1 .. t, oldest first; frame 0 fills every slot at the start.
  if (im.seen == 0) {
    for (int i = 0; i < im.stack; ++i) std::memcpy(im.frames.data() + i * sb, frame, sb);
  } else {
    if (im.stack > 1) std::memmove(im.frames.data(), im.frames.data() + sb, (im.stack - 1) * sb);
    std::memcpy(im.frames.data() + (im.stack - 1) * sb, frame, sb);
  }
  out.frame = im.seen++;
  try {
    im.last_state = im.stateTensor();
    const auto y = im.forward(im.last_state).to(torch::kFloat).contiguous();
    const float* p = y.data_ptr<float>();
    const int64_t n = y.numel();
    for (int64_t i = 0; i < n; ++i) {
      if (!std::isfinite(p[i])) {
        out.error = "the model produced a non-finite output";
        return out;
      }
    }
    if (out.discrete) {
      int best = 0;
      for (int64_t i = 1; i < n; ++i)
        if (p[i] > p[best]) best = static_cast<int>(i);
      out.index = best;
    } else {
      out.continuous.resize(n);
      for (int64_t i = 0; i < n; ++i) out.continuous[i] = std::max(-1.0f, std::min(1.0f, p[i]));
    }
  } catch (const c10::Error& e) {
    out.error = std::string("forward pass failed: ") + e.what_without_backtrace();
    return out;
  }
  out.ok = true;
  return out;
}

bool PolicyRunner::conditioned() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->conditioned;
}

DemoSummary PolicyRunner::demo() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->summary;
}

std::vector<RecordedDemo> PolicyRunner::demoRecordings() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->recordings;
}

std::vector<float> PolicyRunner::embedding() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->z_values;
}

const std::string& PolicyRunner::env() const { return impl_->meta.config.env; }
const std::string& PolicyRunner::checkpointDir() const { return impl_->dir; }
std::int64_t PolicyRunner::step() const { return impl_->meta.step; }
CheckpointSummary PolicyRunner::checkpoint() const {
  const CheckpointMeta& m = impl_->meta;
  CheckpointSummary s;
  s.dir = impl_->dir;
  s.env = m.config.env;
  s.step = m.step;
  s.dataset_fingerprint = m.dataset_fingerprint;
  s.labels_file = m.labels_file;
  s.git_commit = m.git_commit;
  s.compute_seconds = m.compute_seconds;
  s.created = m.created;
  return s;
}
const ExperimentConfig& PolicyRunner::trainerConfig() const { return impl_->meta.config; }
int PolicyRunner::modelImageSize() const { return impl_->image_size; }
int PolicyRunner::frameStack() const { return impl_->stack; }
bool PolicyRunner::discrete() const { return impl_->meta.io.discrete; }
int PolicyRunner::actionDim() const {
  return impl_->meta.io.discrete ? 1 : impl_->meta.io.action_dim;
}
int PolicyRunner::actionClasses() const {
  return impl_->meta.io.discrete ? impl_->meta.io.num_classes : 0;
}
int PolicyRunner::embeddingDim() const { return impl_->model_config.embedding_dim; }
int PolicyRunner::numThreads() const { return torch::get_num_threads(); }

}  // namespace ssosil_learning
