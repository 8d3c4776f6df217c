#include "ssosil_learning/config/experiment_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {
namespace {

// One list of fields drives reading, writing and the unknown-key check, so the three can
// never disagree about a key's name.
template <class V>
void visitFields(AugmentConfig& c, V& v) {
  v.field("crop_scale_min", c.crop_scale_min);
  v.field("crop_scale_max", c.crop_scale_max);
  v.field("crop_ratio_min", c.crop_ratio_min);
  v.field("crop_ratio_max", c.crop_ratio_max);
  v.field("hflip_prob", c.hflip_prob);
  v.field("vflip_prob", c.vflip_prob);
  v.field("noise_std", c.noise_std);
}

template <class V>
void visitFields(ModelConfig& c, V& v) {
  v.field("frame_stack", c.frame_stack);
  v.field("image_size", c.image_size);
  v.field("conv_channels", c.conv_channels);
  v.field("conv_strides", c.conv_strides);
  v.field("feature_dim", c.feature_dim);
  v.field("embedding_dim", c.embedding_dim);
  v.field("hidden", c.hidden);
  v.field("film_blocks", c.film_blocks);
  v.field("conv_film", c.conv_film);
  v.field("shared_frame_encoder", c.shared_frame_encoder);
  // Removed options (measured no gain): checkpoints that recorded them off still load.
  v.retired("group_norm");
  v.retired("coord_conv");
  v.field("input_scale", c.input_scale);
  v.field("film_zero_init", c.film_zero_init);
  v.field("conditioning", c.conditioning);
  v.field("demo_encoder", c.demo_encoder);
  v.field("transformer_layers", c.transformer_layers);
  v.field("transformer_heads", c.transformer_heads);
  v.field("d_model", c.d_model);
  v.field("max_demo_frames", c.max_demo_frames);
  v.field("status_rows", c.status_rows);
}

template <class V>
void visitFields(LossConfig& c, V& v) {
  v.retired("imitation", true);  // training without imitation measured no gain
  v.field("contrastive_weight", c.contrastive_weight);
  v.field("temperature", c.temperature);
  v.field("self_supervised_weight", c.self_supervised_weight);
  v.field("pseudo_pair_weight", c.pseudo_pair_weight);
  v.field("augment_labelled", c.augment_labelled);
  v.field("hue_rotation", c.hue_rotation);
  v.retired("augment_pseudo_demos");  // removed (no measured gain); recorded off, it loads
  v.section("augment", [&](V& sub) { visitFields(c.augment, sub); });
}

template <class V>
void visitFields(OptimConfig& c, V& v) {
  v.field("batch_size", c.batch_size);
  v.field("pairs_per_task", c.pairs_per_task);
  v.field("samples_per_pair", c.samples_per_pair);
  v.field("ssl_batch_size", c.ssl_batch_size);
  v.field("pseudo_batch_size", c.pseudo_batch_size);
  v.field("lr", c.lr);
  v.field("warmup_steps", c.warmup_steps);
  v.field("cosine_decay", c.cosine_decay);
  v.field("min_lr_ratio", c.min_lr_ratio);
  v.field("grad_clip_norm", c.grad_clip_norm);
  v.field("weight_decay", c.weight_decay);
}

template <class V>
void visitFields(ExperimentConfig& c, V& v) {
  v.field("env", c.env);
  v.field("phase", c.phase);
  v.field("seed", c.seed);
  v.field("threads", c.threads);
  v.field("device", c.device);
  v.field("precision", c.precision);
  v.field("dataset_dir", c.dataset_dir);
  v.field("labels_file", c.labels_file);
  v.field("robot_file", c.robot_file);
  v.field("run_dir", c.run_dir);
  v.field("steps", c.steps);
  v.field("checkpoint_every", c.checkpoint_every);
  v.field("keep_checkpoints", c.keep_checkpoints);
  v.field("log_every_seconds", c.log_every_seconds);
  v.field("metrics_every", c.metrics_every);
  v.field("resume", c.resume);
  v.field("init_checkpoint", c.init_checkpoint);
  v.field("plot_script", c.plot_script);
  v.section("model", [&](V& sub) { visitFields(c.model, sub); });
  v.section("loss", [&](V& sub) { visitFields(c.loss, sub); });
  v.section("optim", [&](V& sub) { visitFields(c.optim, sub); });
}

class Reader {
 public:
  Reader(const YAML::Node& node, std::string prefix) : node_(node), prefix_(std::move(prefix)) {
    if (node_ && !node_.IsNull() && !node_.IsMap())
      throw ConfigError("config key '" + (prefix_.empty() ? std::string("<root>") : prefix_) +
                        "': expected a map");
  }

  template <class T>
  void field(const char* key, T& value) {
    known_.insert(key);
    if (!node_.IsMap()) return;
    const YAML::Node v = node_[key];
    if (!v) return;
    try {
      read(v, value);
    } catch (const YAML::Exception&) {
      throw ConfigError("config key '" + prefix_ + key + "': cannot parse '" + dump(v) + "'");
    }
  }

  // A removed boolean option: accepted when false (as configs and checkpoints of earlier
  // versions recorded it), refused when true.
  // A removed switch: old configs load when they record it at the value the code now always
  // has.
  void retired(const char* key, bool kept = false) {
    known_.insert(key);
    if (!node_.IsMap() || !node_[key] || node_[key].IsNull()) return;
    const YAML::Node v = node_[key];
    bool value = !kept;
    try {
      value = v.as<bool>();
    } catch (const YAML::Exception&) {
    }
    if (value != kept)
      throw ConfigError("config key '" + prefix_ + key + "' was removed (it measured no gain); " +
                        "only " + (kept ? "true" : "false") + " is accepted");
  }

  template <class F>
  void section(const char* key, F&& visit) {
    known_.insert(key);
    const YAML::Node v = node_.IsMap() ? node_[key] : YAML::Node();
    Reader sub(v, prefix_ + key + ".");
    visit(sub);
    sub.finish();
  }

  // Every key of this map must be one a field() or section() call named.
  void finish() const {
    if (!node_.IsMap()) return;
    for (const auto& kv : node_) {
      // YAML also allows lists and mappings as keys.
      if (!kv.first.IsScalar())
        throw ConfigError("a config key that is not a name" +
                          (prefix_.empty() ? std::string() : " under '" + prefix_ + "'"));
      const std::string key = kv.first.Scalar();
      if (!known_.count(key)) throw ConfigError("unknown config key '" + prefix_ + key + "'");
    }
  }

 private:
  static std::string dump(const YAML::Node& v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }
  static void read(const YAML::Node& v, std::string& out) {
    out = v.IsNull() ? std::string() : v.as<std::string>();
  }
  static void read(const YAML::Node& v, unsigned& out) {
    // Read wide so "-1" is refused instead of wrapping around.
    const long long x = v.as<long long>();
    if (x < 0 || x > static_cast<long long>(std::numeric_limits<std::uint32_t>::max()))
      throw YAML::Exception(YAML::Mark(), "out of range");
    out = static_cast<unsigned>(x);
  }
  template <class T>
  static void read(const YAML::Node& v, T& out) {
    out = v.as<T>();
  }

  YAML::Node node_;
  std::string prefix_;
  std::set<std::string> known_;
};

class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}
  void field(const char* key, const double& value) {
    out_ << YAML::Key << key << YAML::Value << formatDouble(value);
  }
  void field(const char* key, const std::vector<int>& value) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << value;
  }
  template <class T>
  void field(const char* key, const T& value) {
    out_ << YAML::Key << key << YAML::Value << value;
  }
  void retired(const char*, bool = false) {}  // never written
  template <class F>
  void section(const char* key, F&& visit) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    visit(*this);
    out_ << YAML::EndMap;
  }

 private:
  YAML::Emitter& out_;
};

void require(bool ok, const std::string& key, const std::string& rule) {
  if (!ok) throw ConfigError("config key '" + key + "' out of range: " + rule);
}

ExperimentConfig fromNode(const YAML::Node& root) {
  ExperimentConfig config;
  Reader reader(root, "");
  visitFields(config, reader);
  reader.finish();
  config.validate();
  return config;
}

}  // namespace

void ModelConfig::validate() const {
  require(frame_stack >= 1 && frame_stack <= 8, "model.frame_stack", "1..8");
  require(image_size == 0 || (image_size >= 8 && image_size <= 512), "model.image_size",
          "0 (dataset size) or 8..512");
  require(conv_channels.size() == 5, "model.conv_channels", "exactly 5 layers");
  for (int c : conv_channels) require(c >= 1 && c <= 1024, "model.conv_channels", "1..1024");
  require(conv_strides.size() == 5, "model.conv_strides", "exactly 5 layers");
  for (int s : conv_strides) require(s == 1 || s == 2, "model.conv_strides", "1 or 2");
  require(feature_dim >= 1 && feature_dim <= 4096, "model.feature_dim", "1..4096");
  require(embedding_dim >= 2 && embedding_dim <= 4096, "model.embedding_dim", "2..4096");
  require(hidden >= 1 && hidden <= 4096, "model.hidden", "1..4096");
  require(film_blocks >= 0 && film_blocks <= 16, "model.film_blocks", "0..16");
  require(std::isfinite(input_scale) && input_scale > 0 && input_scale <= 100, "model.input_scale",
          "(0, 100]");
  require(conditioning == "demo" || conditioning == "task", "model.conditioning",
          "demo (one-shot) or task (oracle)");
  require(demo_encoder == "final_frame" || demo_encoder == "transformer" ||
              demo_encoder == "compositional",
          "model.demo_encoder", "final_frame, transformer or compositional");
  require(transformer_layers >= 1 && transformer_layers <= 12, "model.transformer_layers", "1..12");
  require(transformer_heads >= 1 && transformer_heads <= 16, "model.transformer_heads", "1..16");
  require(d_model >= 2 && d_model <= 1024, "model.d_model", "2..1024");
  require(d_model % transformer_heads == 0, "model.d_model",
          "a multiple of model.transformer_heads");
  require(max_demo_frames >= 0, "model.max_demo_frames", "0 (all) or >= 1");
  require(status_rows >= 0 && status_rows <= 8, "model.status_rows", "0..8");
  if (demo_encoder == "compositional")
    require(embedding_dim % 2 == 0, "model.embedding_dim",
            "even for the compositional encoder (z = [z1, z2])");
}

bool ModelConfig::operator==(const ModelConfig& o) const {
  return frame_stack == o.frame_stack && image_size == o.image_size &&
         conv_channels == o.conv_channels && conv_strides == o.conv_strides &&
         feature_dim == o.feature_dim && embedding_dim == o.embedding_dim && hidden == o.hidden &&
         film_blocks == o.film_blocks && conv_film == o.conv_film &&
         shared_frame_encoder == o.shared_frame_encoder && input_scale == o.input_scale &&
         film_zero_init == o.film_zero_init && conditioning == o.conditioning &&
         demo_encoder == o.demo_encoder && transformer_layers == o.transformer_layers &&
         transformer_heads == o.transformer_heads && d_model == o.d_model &&
         max_demo_frames == o.max_demo_frames && status_rows == o.status_rows;
}

void AugmentConfig::validate() const {
  require(crop_scale_min > 0 && crop_scale_min <= 1, "loss.augment.crop_scale_min", "(0, 1]");
  require(crop_scale_max >= crop_scale_min && crop_scale_max <= 1, "loss.augment.crop_scale_max",
          "[crop_scale_min, 1]");
  require(crop_ratio_min > 0 && crop_ratio_min <= 10, "loss.augment.crop_ratio_min", "(0, 10]");
  require(crop_ratio_max >= crop_ratio_min && crop_ratio_max <= 10, "loss.augment.crop_ratio_max",
          "[crop_ratio_min, 10]");
  require(hflip_prob >= 0 && hflip_prob <= 1, "loss.augment.hflip_prob", "[0, 1]");
  require(vflip_prob >= 0 && vflip_prob <= 1, "loss.augment.vflip_prob", "[0, 1]");
  require(noise_std >= 0 && noise_std <= 255, "loss.augment.noise_std", "[0, 255]");
}

void LossConfig::validate() const {
  require(contrastive_weight >= 0 && contrastive_weight <= 1e4, "loss.contrastive_weight",
          "[0, 1e4]");
  require(temperature > 0 && temperature <= 10, "loss.temperature", "(0, 10]");
  require(self_supervised_weight >= 0 && self_supervised_weight <= 1e4,
          "loss.self_supervised_weight", "[0, 1e4]");
  require(pseudo_pair_weight >= 0 && pseudo_pair_weight <= 1e4, "loss.pseudo_pair_weight",
          "[0, 1e4]");
  require(hue_rotation >= 0 && hue_rotation <= 1, "loss.hue_rotation", "[0, 1]");
  augment.validate();
}

void OptimConfig::validate() const {
  require(batch_size >= 2 && batch_size <= 65536, "optim.batch_size", "2..65536");
  require(pairs_per_task >= 1 && pairs_per_task <= batch_size, "optim.pairs_per_task",
          "1..optim.batch_size");
  require(samples_per_pair >= 1 && samples_per_pair <= 64, "optim.samples_per_pair", "1..64");
  require(ssl_batch_size >= 2 && ssl_batch_size <= 65536, "optim.ssl_batch_size", "2..65536");
  require(pseudo_batch_size >= 1 && pseudo_batch_size <= 65536, "optim.pseudo_batch_size",
          "1..65536");
  require(lr > 0 && lr < 1, "optim.lr", "(0, 1)");
  require(warmup_steps >= 0, "optim.warmup_steps", ">= 0");
  require(min_lr_ratio >= 0 && min_lr_ratio <= 1, "optim.min_lr_ratio", "[0, 1]");
  require(grad_clip_norm >= 0, "optim.grad_clip_norm", ">= 0 (0 = off)");
  require(weight_decay >= 0 && weight_decay < 1, "optim.weight_decay", "[0, 1)");
}

void ExperimentConfig::validate() const {
  require(!env.empty(), "env", "non-empty");
  require(!phase.empty(), "phase", "non-empty");
  require(threads >= 1 && threads <= 256, "threads", "1..256");
  require(device == "cpu" || device.rfind("cuda", 0) == 0, "device", "cpu or cuda[:N]");
  require(precision == "fp32" || precision == "bf16" || precision == "auto", "precision",
          "fp32, bf16 or auto");
  require(steps >= 1, "steps", ">= 1");
  require(checkpoint_every >= 0, "checkpoint_every", ">= 0 (0 = only at the end)");
  require(keep_checkpoints >= 0, "keep_checkpoints", ">= 0 (0 = keep all)");
  require(log_every_seconds > 0, "log_every_seconds", "> 0");
  require(metrics_every >= 1, "metrics_every", ">= 1");
  model.validate();
  loss.validate();
  optim.validate();
  if (model.conditioning == "task") {
    // The oracle sees only labelled demos through their task id: no demo embedding to shape.
    require(loss.contrastive_weight == 0, "loss.contrastive_weight",
            "0 for model.conditioning task (the oracle has no demo embedding)");
    require(loss.self_supervised_weight == 0, "loss.self_supervised_weight",
            "0 for model.conditioning task (the oracle has no demo embedding)");
    require(loss.hue_rotation == 0, "loss.hue_rotation",
            "0 for model.conditioning task (its task id cannot take the states' colours)");
  }
}

ExperimentConfig loadExperimentConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("cannot read config " + path + ": " + e.what());
  }
  try {
    return fromNode(root);
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

ExperimentConfig experimentConfigFromYaml(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(std::string("cannot parse config: ") + e.what());
  }
  return fromNode(root);
}

std::string experimentConfigToYaml(const ExperimentConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Writer writer(out);
  visitFields(const_cast<ExperimentConfig&>(config), writer);  // Writer only reads
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveExperimentConfig(const ExperimentConfig& config, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream file(tmp);
    file << experimentConfigToYaml(config);
    if (!file) throw ConfigError("cannot write config " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw ConfigError("cannot rename " + tmp + " to " + path);
}

void applyOverride(ExperimentConfig& config, const std::string& key_equals_value) {
  const auto eq = key_equals_value.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("override '" + key_equals_value + "': expected key=value");
  const std::string key = key_equals_value.substr(0, eq);
  const std::string text = key_equals_value.substr(eq + 1);

  // Edit the YAML form of the config, then re-read it, so overrides go through exactly
  // the parser and checks a config file does.
  YAML::Node root = YAML::Load(experimentConfigToYaml(config));
  YAML::Node node = root;
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!node.IsMap() || !node[parts[i]]) throw ConfigError("unknown config key '" + key + "'");
    if (i + 1 < parts.size()) {
      node.reset(node[parts[i]]);
    } else {
      YAML::Node value;
      try {
        value = YAML::Load(text);
      } catch (const YAML::Exception&) {
        throw ConfigError("config key '" + key + "': cannot parse '" + text + "'");
      }
      if (node[parts[i]].IsMap()) throw ConfigError("config key '" + key + "' is a section");
      node[parts[i]] = value;
    }
  }
  config = fromNode(root);
}

}  // namespace ssosil_learning
