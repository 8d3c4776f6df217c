#pragma once
// Pipeline::Impl, private to the pipeline_*.cpp files that define its methods.

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/pipeline/pipeline.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {
namespace detail {

using Clock = std::chrono::steady_clock;

inline void emitScores(YAML::Emitter& y, const std::vector<std::pair<int, double>>& scores) {
  y << YAML::BeginMap;
  for (const auto& [k, s] : scores) y << YAML::Key << k << YAML::Value << formatDouble(s);
  y << YAML::EndMap;
}

}  // namespace detail

struct Pipeline::Impl {
  ExperimentConfig base;
  PipelineOptions opts;
  PipelineHooks hooks;
  std::shared_ptr<const DemoDataset> dataset;
  LabelSet labels;
  std::optional<std::vector<int>> true_tasks;  // evaluation only, read once when needed
  std::shared_ptr<WorkerGroup> group;          // data-parallel workers, if any

  // This process runs the pipeline: the only one, or worker 0.
  bool lead() const { return !group || workerRank(*group) == 0; }
  // Worker 0 tells the others what comes next: a training phase, "done" or "failed: ...".
  void announce(const std::string& next) {
    if (group) followWorker0(*group, "next", next, next == "done" || next.rfind("failed", 0) == 0);
  }

  void log(const std::string& m) const {
    if (hooks.log) hooks.log(m);
  }

  // pipeline_plan.cpp: settings checks, phase configs, relabel requests, the dir's signature.
  void init();
  ExperimentConfig phaseConfig(const std::string& phase) const;
  RelabelRequest relabelRequest(int round) const;
  std::string signature() const;
  void checkDir() const;

  // pipeline_phases.cpp: the phases worker 0 runs, and the other workers' share of them.
  PipelineResult follow(const std::function<bool(const PipelineProgress&)>& progress);
  PhaseResult trainPhase(const std::string& phase, int round,
                         const std::vector<std::pair<std::size_t, std::size_t>>* pseudo_pairs,
                         const std::string& pairs_file, const std::string& labels_file,
                         const std::function<bool(const PipelineProgress&)>& emit);
  RelabelResult runRelabel(int round, const PhaseResult& teacher,
                           const std::function<bool(const PipelineProgress&)>& emit);

  // pipeline_files.cpp: pipeline.yaml, and the phase.yaml a finished phase left.
  void writeSummary(const PipelineResult& result, const std::string& status, double seconds,
                    const std::string& error = "") const;
  void emitLabelsUsed(YAML::Emitter& y) const;
  std::optional<PhaseResult> finishedPhase(const std::string& phase, std::int64_t steps) const;

  // pipeline_evaluation.cpp: TR on the labelled validation demos and on ground truth.
  std::vector<int> validationTasks() const;
  double validationTr(const PhaseResult& phase) const;
  const std::vector<int>& evaluationTasks();
};

}  // namespace ssosil_learning
