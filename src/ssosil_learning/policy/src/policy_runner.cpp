#include "ssosil_learning/policy/policy_runner.h"

#include <torch/torch.h>

#include <filesystem>
#include <sstream>
#include <tuple>

#include "policy_runner_impl.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/util/process_heap.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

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

void PolicyRunner::Impl::load() {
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
      throw CheckpointError("checkpoint " + dir + ": model.pt buffer '" + b.key() + "' has shape " +
                            shapeText(b.value().sizes()) + ", expected " +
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

PolicyRunner::PolicyRunner(const PolicyRunnerConfig& config) : impl_(std::make_unique<Impl>()) {
  config.validate();
  impl_->config = config;
  if (config.threads > 0) torch::set_num_threads(config.threads);
  keepFreedHeapMemory();
  impl_->load();
}

PolicyRunner::~PolicyRunner() = default;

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
