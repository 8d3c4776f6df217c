#include "ssosil_learning/model/checkpoint_files.h"

#include <torch/version.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <utility>
#include <vector>

#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

constexpr const char* PREFIX = "ckpt_";

bool isComplete(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::exists(dir / CHECKPOINT_META_FILE, ec) &&
         fs::exists(dir / CHECKPOINT_MODEL_FILE, ec);
}

// Step of a "ckpt_000500" name, or -1 (".tmp" directories and other names).
std::int64_t stepOfName(const std::string& name) {
  if (name.rfind(PREFIX, 0) != 0) return -1;
  const std::string digits = name.substr(std::string(PREFIX).size());
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return -1;
  return std::stoll(digits);
}

std::vector<std::pair<std::int64_t, fs::path>> completeCheckpoints(const fs::path& run_dir) {
  std::vector<std::pair<std::int64_t, fs::path>> out;
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) return out;
  for (const auto& entry : fs::directory_iterator(run_dir, ec)) {
    const std::int64_t step = stepOfName(entry.path().filename().string());
    if (step >= 0 && isComplete(entry.path())) out.emplace_back(step, entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Target of run_dir/latest: a symlink, or a file holding the directory name (file systems
// without symlinks).
fs::path latestTarget(const fs::path& run_dir) {
  const fs::path latest = run_dir / LATEST_CHECKPOINT_LINK;
  std::error_code ec;
  if (fs::is_symlink(latest, ec)) {
    const fs::path target = fs::read_symlink(latest, ec);
    if (ec) return {};
    return target.is_absolute() ? target : run_dir / target;
  }
  if (fs::is_regular_file(latest, ec)) {
    std::ifstream in(latest);
    std::string name;
    std::getline(in, name);
    if (!name.empty()) return run_dir / name;
  }
  return {};
}

}  // namespace

std::string checkpointName(std::int64_t step) {
  std::ostringstream os;
  os << PREFIX << std::setw(6) << std::setfill('0') << step;
  return os.str();
}

bool isCheckpointDir(const std::string& dir) { return isComplete(dir); }

std::string latestCheckpoint(const std::string& run_dir) {
  const fs::path target = latestTarget(run_dir);
  if (!target.empty() && isComplete(target)) return target.string();
  const auto all = completeCheckpoints(run_dir);
  return all.empty() ? std::string() : all.back().second.string();
}

bool hasCheckpoint(const std::string& path) {
  return isComplete(path) || !latestCheckpoint(path).empty();
}

std::string resolveCheckpoint(const std::string& path) {
  if (isComplete(path)) return path;
  const std::string latest = latestCheckpoint(path);
  if (!latest.empty()) return latest;
  const fs::path dir(path);
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw CheckpointError("checkpoint " + path + " does not exist");
  const bool meta = fs::exists(dir / CHECKPOINT_META_FILE, ec);
  const bool model = fs::exists(dir / CHECKPOINT_MODEL_FILE, ec);
  if (meta != model)  // one file of a checkpoint dir: name the other
    throw CheckpointError("checkpoint " + path + " has no " +
                          (meta ? CHECKPOINT_MODEL_FILE : CHECKPOINT_META_FILE));
  throw CheckpointError("no complete checkpoint (" + std::string(CHECKPOINT_META_FILE) + " + " +
                        CHECKPOINT_MODEL_FILE + ") at " + path + " (nor in its '" +
                        LATEST_CHECKPOINT_LINK + "')");
}

void writeCheckpointMeta(const CheckpointMeta& meta, const std::string& path) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "step" << YAML::Value << meta.step;
  out << YAML::Key << "seed" << YAML::Value << meta.seed;
  out << YAML::Key << "dataset_fingerprint" << YAML::Value << meta.dataset_fingerprint;
  out << YAML::Key << "labels_file" << YAML::Value << meta.labels_file;
  out << YAML::Key << "git_commit" << YAML::Value << meta.git_commit;
  out << YAML::Key << "compute_seconds" << YAML::Value << meta.compute_seconds;
  out << YAML::Key << "created" << YAML::Value << (meta.created.empty() ? utcNow() : meta.created);
  out << YAML::Key << "torch_version" << YAML::Value << TORCH_VERSION;
  out << YAML::Key << "io" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "image_size" << YAML::Value << meta.io.image_size;
  out << YAML::Key << "action_dim" << YAML::Value << meta.io.action_dim;
  out << YAML::Key << "discrete" << YAML::Value << meta.io.discrete;
  out << YAML::Key << "num_classes" << YAML::Value << meta.io.num_classes;
  out << YAML::Key << "num_tasks" << YAML::Value << meta.io.num_tasks;
  out << YAML::EndMap;
  out << YAML::Key << "config" << YAML::Value << YAML::Load(experimentConfigToYaml(meta.config));
  out << YAML::EndMap;
  try {
    writeFileChecked(path, std::string(out.c_str()) + "\n");
  } catch (const LearningError& e) {
    throw CheckpointError(e.what());
  }
}

CheckpointMeta readCheckpointMeta(const std::string& checkpoint_dir) {
  const std::string path = (fs::path(checkpoint_dir) / CHECKPOINT_META_FILE).string();
  CheckpointMeta meta;
  try {
    const YAML::Node n = YAML::LoadFile(path);
    meta.step = n["step"].as<std::int64_t>();
    meta.seed = n["seed"].as<unsigned>(0);
    meta.dataset_fingerprint = n["dataset_fingerprint"].as<std::string>("");
    meta.labels_file = n["labels_file"].as<std::string>("");
    meta.git_commit = n["git_commit"].as<std::string>("unknown");
    meta.compute_seconds = n["compute_seconds"].as<double>(0.0);
    meta.created = n["created"].as<std::string>("");
    const YAML::Node io = n["io"];
    meta.io.image_size = io["image_size"].as<int>();
    meta.io.action_dim = io["action_dim"].as<int>();
    meta.io.discrete = io["discrete"].as<bool>();
    meta.io.num_classes = io["num_classes"].as<int>();
    meta.io.num_tasks = io["num_tasks"].as<int>(0);
    std::ostringstream config;
    config << n["config"];
    meta.config = experimentConfigFromYaml(config.str());
  } catch (const YAML::Exception& e) {
    throw CheckpointError("checkpoint meta " + path + ": " + e.what());
  } catch (const ConfigError& e) {
    throw CheckpointError("checkpoint meta " + path + ": " + e.what());
  }
  return meta;
}

void pruneCheckpoints(const std::string& run_dir, int keep) {
  if (keep <= 0) return;
  const auto all = completeCheckpoints(run_dir);
  const fs::path latest = latestTarget(run_dir);
  std::error_code ec;
  for (std::size_t i = 0; i + keep < all.size(); ++i) {
    if (fs::equivalent(all[i].second, latest, ec)) continue;
    fs::remove_all(all[i].second, ec);
  }
}

}  // namespace ssosil_learning
