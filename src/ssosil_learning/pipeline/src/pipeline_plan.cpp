// Pipeline::Impl's plan: settings checks, phase configs, relabel requests, the dir's signature.
#include "pipeline_impl.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/relabel/relabel_settings.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

void Pipeline::Impl::init() {
  opts.validate();
  base.validate();
  // A bad student override is refused now, not after the teacher's hours of training.
  if (opts.rounds > 0) phaseConfig(studentPhase(1)).validate();
  if (opts.rounds > 0 && base.loss.pseudo_pair_weight <= 0)
    throw ConfigError(
        "pipeline: students learn from pseudo-pairs through the imitation loss: "
        "loss.pseudo_pair_weight > 0");
  if (opts.stop_on_validation_tr && labels.validation.size() < 2)
    throw ConfigError("pipeline: the stopping rule needs 2 or more validation demos in " +
                      base.labels_file + ", it has " + std::to_string(labels.validation.size()));
  if (labels.unlabelled.empty() && opts.rounds > 0) {
    // Every demo labelled (train.launch's default split): the teacher is the result.
    log("the labels (" + (base.labels_file.empty() ? std::string("in memory") : base.labels_file) +
        ") leave no unlabelled demo: the teacher trains and the " + std::to_string(opts.rounds) +
        " relabel round(s) are skipped");
    opts.rounds = 0;
  }
  // The workers must agree on everything that shapes the results: the dir's signature.
  if (hooks.distributed.enabled()) group = joinWorkers(hooks.distributed, signature());
}

ExperimentConfig Pipeline::Impl::phaseConfig(const std::string& phase) const {
  ExperimentConfig c = base;
  c.phase = phase;
  c.run_dir = phaseDir(opts.dir, phase);
  c.resume = true;
  const int round = trainerRound(phase);
  if (round == 0) {
    if (opts.teacher_steps > 0) c.steps = opts.teacher_steps;
    return c;
  }
  if (round < 1) throw ConfigError("pipeline: no trainer phase " + phase);
  if (opts.student_steps > 0) c.steps = opts.student_steps;
  // Its own initialisation (unless warm-started) and batch order, not the teacher's.
  c.seed = base.seed + static_cast<unsigned>(round);
  for (const auto& o : opts.student_overrides) applyOverride(c, o);
  if (opts.warm_start) c.init_checkpoint = relabellingRunDir(opts.dir, round);
  return c;
}

RelabelRequest Pipeline::Impl::relabelRequest(int round) const {
  RelabelRequest r;
  static_cast<RelabelSettings&>(r) = opts;
  r.round = round;
  // The teacher's embedding of a few labels clusters too poorly to label (round 1 pairs).
  r.label_clusters = round >= 2 ? opts.label_clusters : 0;
  r.seed = base.seed + static_cast<unsigned>(round);
  r.threads = base.threads;
  r.out_dir = relabelDir(opts.dir, round);
  r.teacher_checkpoint = relabellingRunDir(opts.dir, round);
  r.report_ks = opts.report_ks;
  return r;
}

// Everything that shapes the results, except `rounds` (raising it continues the pipeline).
std::string Pipeline::Impl::signature() const {
  ExperimentConfig c = phaseConfig(TEACHER_PHASE);
  const ExperimentConfig defaults;
  // Paths, bookkeeping and speed knobs do not change what is learnt.
  c.dataset_dir = defaults.dataset_dir;
  c.labels_file = defaults.labels_file;
  c.run_dir = defaults.run_dir;
  c.phase = defaults.phase;
  c.threads = defaults.threads;  // a resumed run may use other cores
  c.resume = defaults.resume;
  c.log_every_seconds = defaults.log_every_seconds;
  c.plot_script = defaults.plot_script;
  c.checkpoint_every = defaults.checkpoint_every;
  c.keep_checkpoints = defaults.keep_checkpoints;
  c.metrics_every = defaults.metrics_every;
  YAML::Emitter y;
  y << YAML::BeginMap;
  emitRelabelSettings(y, opts);
  if (opts.warm_start) y << YAML::Key << "warm_start" << YAML::Value << true;
  if (!opts.student_overrides.empty())
    y << YAML::Key << "student_overrides" << YAML::Value << YAML::Flow << opts.student_overrides;
  y << YAML::Key << "teacher_steps" << YAML::Value << phaseConfig(TEACHER_PHASE).steps;
  y << YAML::Key << "student_steps" << YAML::Value << phaseConfig(studentPhase(1)).steps;
  y << YAML::Key << "dataset_fingerprint" << YAML::Value << dataset->fingerprint();
  y << YAML::Key << "labels_hash" << YAML::Value << labels.trainingDigest();
  y << YAML::Key << "config" << YAML::Value << YAML::Load(experimentConfigToYaml(c));
  y << YAML::EndMap;
  return y.c_str();
}

void Pipeline::Impl::checkDir() const {
  std::error_code ec;
  fs::create_directories(opts.dir, ec);
  if (!fs::is_directory(opts.dir)) throw ConfigError("pipeline: cannot create " + opts.dir);
  const fs::path summary = fs::path(opts.dir) / PIPELINE_SUMMARY_FILE;
  if (!fs::exists(summary)) return;
  YAML::Node stored;
  try {
    stored = YAML::LoadFile(summary.string())["settings"];
  } catch (const YAML::Exception& e) {
    throw ConfigError("pipeline: " + summary.string() + ": " + e.what());
  }
  const YAML::Node now = YAML::Load(signature());
  if (!stored) return;
  // The stored settings through their readers: settings added since the dir was made
  // compare equal at their defaults.
  try {
    for (const auto& kv : YAML::Load(relabelSettingsYaml(readRelabelSettings(stored))))
      stored[kv.first.as<std::string>()] = kv.second;
  } catch (const YAML::Exception& e) {
    throw ConfigError("pipeline: " + summary.string() + ": " + e.what());
  }
  // The stored config through the loader: keys added since the dir was made compare equal
  // at their defaults, keys removed since (retired at the value the code now always has)
  // drop out.
  if (stored["config"]) {
    try {
      stored["config"] = YAML::Load(
          experimentConfigToYaml(experimentConfigFromYaml(YAML::Dump(stored["config"]))));
    } catch (const ConfigError& e) {
      throw ConfigError("pipeline: " + summary.string() + ": " + e.what());
    }
  }
  // In the order of today's keys, so only values can differ.
  YAML::Node ordered(YAML::NodeType::Map);
  const YAML::Node& was = stored;  // const: a lookup adds no key
  for (const auto& kv : now) {
    const std::string key = kv.first.as<std::string>();
    if (was[key]) ordered[key] = was[key];
  }
  for (const auto& kv : was) {
    const std::string key = kv.first.as<std::string>();
    if (!now[key]) ordered[key] = kv.second;
  }
  const std::string a = YAML::Dump(ordered), b = YAML::Dump(now);
  if (a == b) return;
  // Name the first setting that differs.
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (std::getline(sa, la) && std::getline(sb, lb) && la == lb) {
  }
  throw ConfigError("pipeline: " + opts.dir + " was started with other settings ('" + la +
                    "' there, '" + lb + "' now); use a new pipeline dir or remove it");
}

}  // namespace ssosil_learning
