// Pipeline::Impl's files: pipeline.yaml (rewritten as the run goes) and a phase.yaml read back.
#include "pipeline_impl.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

using detail::emitScores;

namespace {

std::vector<std::pair<int, double>> readScores(const YAML::Node& n) {
  std::vector<std::pair<int, double>> out;
  if (n && n.IsMap())
    for (const auto& kv : n) out.emplace_back(kv.first.as<int>(), kv.second.as<double>());
  return out;
}

}  // namespace

void Pipeline::Impl::writeSummary(const PipelineResult& result, const std::string& status,
                                  double seconds, const std::string& error) const {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "status" << YAML::Value << status;
  if (!error.empty()) y << YAML::Key << "error" << YAML::Value << error;
  y << YAML::Key << "rounds" << YAML::Value << opts.rounds;
  y << YAML::Key << "dataset_dir" << YAML::Value << absolutePath(dataset->dir());
  y << YAML::Key << "dataset_fingerprint" << YAML::Value << dataset->fingerprint();
  y << YAML::Key << "labels_file" << YAML::Value << base.labels_file;
  y << YAML::Key << "labelled_fraction" << YAML::Value << formatDouble(labels.labelled_fraction);
  emitLabelsUsed(y);
  y << YAML::Key << "seed" << YAML::Value << base.seed;
  y << YAML::Key << "git_commit" << YAML::Value << hooks.git_commit;
  y << YAML::Key << "updated" << YAML::Value << utcNow();
  y << YAML::Key << "seconds_this_run" << YAML::Value << formatDouble(seconds);
  y << YAML::Key << "phases" << YAML::Value << YAML::BeginSeq;
  for (const PhaseResult& p : result.phases) {
    y << YAML::BeginMap;
    y << YAML::Key << "phase" << YAML::Value << p.phase;
    y << YAML::Key << "dir" << YAML::Value << p.dir;
    y << YAML::Key << "complete" << YAML::Value << p.complete;
    if (!p.checkpoint.empty()) y << YAML::Key << "checkpoint" << YAML::Value << p.checkpoint;
    y << YAML::Key << "step" << YAML::Value << p.step;
    y << YAML::Key << "compute_seconds" << YAML::Value << formatDouble(p.compute_seconds);
    y << YAML::Key << "tr_scores" << YAML::Value;
    emitScores(y, p.tr_scores);
    if (p.validation_tr >= 0)
      y << YAML::Key << "validation_tr1" << YAML::Value << formatDouble(p.validation_tr);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  if (opts.stop_on_validation_tr)
    y << YAML::Key << "stopped_by_rule" << YAML::Value << result.stopped_by_rule;
  for (const auto& p : result.phases) {
    if (p.phase != result.selected) continue;
    y << YAML::Key << "selected" << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "phase" << YAML::Value << p.phase;
    y << YAML::Key << "checkpoint" << YAML::Value << p.checkpoint;
    y << YAML::Key << "by" << YAML::Value
      << (opts.stop_on_validation_tr ? "validation TR@1" : "last phase");
    if (p.validation_tr >= 0)
      y << YAML::Key << "validation_tr1" << YAML::Value << formatDouble(p.validation_tr);
    y << YAML::EndMap;
  }
  y << YAML::Key << "settings" << YAML::Value << YAML::Load(signature());
  y << YAML::EndMap;
  writeFileAtomically((fs::path(opts.dir) / PIPELINE_SUMMARY_FILE).string(),
                      std::string(y.c_str()) + "\n");
}

// Every label the run's decisions read: the labelled demos it trains on, and the
// validation demos when the stopping rule (and with it the selection) reads them; the
// fraction is of the training tasks' demos the file names (labelled, unlabelled,
// validation). validation_tr1 in the phases is a report, like tr_scores: it decides nothing
// without the rule.
void Pipeline::Impl::emitLabelsUsed(YAML::Emitter& y) const {
  const std::size_t trained = labels.labelled.size();
  const std::size_t read = opts.stop_on_validation_tr ? labels.validation.size() : 0;
  const std::size_t demos =
      labels.labelled.size() + labels.unlabelled.size() + labels.validation.size();
  y << YAML::Key << "labels_used" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "labelled" << YAML::Value << trained;
  y << YAML::Key << "validation" << YAML::Value << read;
  y << YAML::Key << "validation_read_by" << YAML::Value
    << (read > 0 ? "the stopping rule and the selection" : "none");
  y << YAML::Key << "total" << YAML::Value << trained + read;
  y << YAML::Key << "training_demos" << YAML::Value << demos;
  y << YAML::Key << "fraction" << YAML::Value
    << formatDouble(demos ? static_cast<double>(trained + read) / demos : 0.0);
  const std::vector<int> unpaired = labels.unpairedTasks(numTasksForLabels(dataset->env(), labels));
  y << YAML::Key << "unpaired_tasks" << YAML::Value << YAML::Flow << unpaired;
  y << YAML::EndMap;
}

std::optional<PhaseResult> Pipeline::Impl::finishedPhase(const std::string& phase,
                                                         std::int64_t steps) const {
  const fs::path file = fs::path(phaseDir(opts.dir, phase)) / PHASE_FILE;
  if (!fs::exists(file)) return std::nullopt;
  try {
    const YAML::Node n = YAML::LoadFile(file.string());
    PhaseResult p;
    p.phase = phase;
    p.dir = absolutePath(phaseDir(opts.dir, phase));
    p.step = n["step"].as<std::int64_t>();
    p.checkpoint = n["checkpoint"].as<std::string>();
    p.compute_seconds = n["compute_seconds"].as<double>(0.0);
    p.tr_scores = readScores(n["tr_scores"]);
    if (p.step != steps || !isCheckpointDir(p.checkpoint)) return std::nullopt;
    p.complete = true;
    p.skipped = true;
    // Not recorded (phase files from before the stopping rule): measured here, once.
    p.validation_tr = n["validation_tr1"] ? n["validation_tr1"].as<double>() : validationTr(p);
    return p;
  } catch (const YAML::Exception&) {
    return std::nullopt;  // a damaged marker: the phase is redone (it resumes)
  }
}

}  // namespace ssosil_learning
