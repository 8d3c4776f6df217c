#include "ssosil_learning/pipeline/pipeline.h"

#include <filesystem>

#include "pipeline_impl.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/relabel/relabel_settings.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

using detail::Clock;

void PipelineOptions::validate() const {
  if (dir.empty()) throw ConfigError("pipeline: dir is unset (--out)");
  if (rounds < 0) throw ConfigError("pipeline: rounds must be >= 0, got " + std::to_string(rounds));
  try {
    RelabelSettings::validate();
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("pipeline: ") + e.what());
  }
  if (teacher_steps < 0) throw ConfigError("pipeline: teacher_steps must be >= 0");
  if (student_steps < 0) throw ConfigError("pipeline: student_steps must be >= 0");
  for (int rk : report_ks)
    if (rk < 1) throw ConfigError("pipeline: report_ks must be >= 1, got " + std::to_string(rk));
  if (label_clusters > 0 && rounds < 2)
    throw ConfigError(
        "pipeline: label_clusters pseudo-labels from round 2 on (round 1's teacher "
        "knows too few labels to cluster by): rounds must be >= 2, got " +
        std::to_string(rounds));
  if (stop_on_validation_tr && rounds < 1)
    throw ConfigError("pipeline: the stopping rule needs rounds >= 1 (the most rounds)");
}

Pipeline::Pipeline(const ExperimentConfig& config, const PipelineOptions& options,
                   const PipelineHooks& hooks)
    : impl_(std::make_unique<Impl>()) {
  if (config.dataset_dir.empty()) throw ConfigError("config key 'dataset_dir' is unset");
  if (config.labels_file.empty()) throw ConfigError("config key 'labels_file' is unset");
  impl_->base = config;
  impl_->opts = options;
  impl_->hooks = hooks;
  impl_->opts.validate();
  impl_->dataset = std::make_shared<DemoDataset>(
      DemoDataset::load(config.dataset_dir, robotLoadOptions(config.robot_file)));
  impl_->labels = LabelSet::load(config.labels_file);
  impl_->init();
}

Pipeline::Pipeline(const ExperimentConfig& config, const PipelineOptions& options,
                   std::shared_ptr<const DemoDataset> dataset, const LabelSet& labels,
                   const PipelineHooks& hooks)
    : impl_(std::make_unique<Impl>()) {
  if (!dataset) throw DataError("pipeline: no dataset");
  impl_->base = config;
  impl_->opts = options;
  impl_->hooks = hooks;
  impl_->dataset = std::move(dataset);
  impl_->labels = labels;
  impl_->init();
}

Pipeline::~Pipeline() = default;

PipelineResult Pipeline::run(const std::function<bool(const PipelineProgress&)>& progress) {
  Impl& im = *impl_;
  if (!im.lead()) return im.follow(progress);
  const auto t0 = Clock::now();
  try {
    im.checkDir();
  } catch (const std::exception& e) {
    try {
      im.announce(std::string("failed: ") + e.what());
    } catch (const std::exception&) {  // the original error matters more
    }
    throw;
  }
  PipelineResult result;
  result.summary_file = absolutePath((fs::path(im.opts.dir) / PIPELINE_SUMMARY_FILE).string());
  bool keep_going = true;
  const auto emit = [&](const PipelineProgress& p) {
    if (!p.message.empty()) im.log(p.message);
    if (progress && !progress(p)) keep_going = false;
    return keep_going;
  };
  const auto finish = [&](bool complete) {
    result.complete = complete;
    result.seconds = secondsSince(t0);
    im.writeSummary(result, complete ? "complete" : "stopped", result.seconds);
    im.announce("done");
    return result;
  };
  im.writeSummary(result, "running", 0.0);
  // pipeline.yaml lists each phase once it ends, so a long run shows how far it got.
  const auto record = [&](const PhaseResult& phase) {
    result.phases.push_back(phase);
    im.writeSummary(result, "running", secondsSince(t0));
  };
  double selected_tr = -1.0;
  const auto consider = [&](const PhaseResult& phase) {
    if (!im.opts.stop_on_validation_tr) {
      result.selected = phase.phase;  // the last one trained
    } else if (phase.validation_tr > selected_tr) {
      selected_tr = phase.validation_tr;
      result.selected = phase.phase;
    }
  };
  // The phases in turn; any throw is recorded in pipeline.yaml before it propagates.
  const auto phases = [&]() -> PipelineResult {
    PhaseResult teacher = im.trainPhase(TEACHER_PHASE, 0, nullptr, "", "", emit);
    if (im.opts.rounds == 0 && teacher.complete) consider(teacher);
    record(teacher);
    if (!teacher.complete || !keep_going) return finish(false);
    for (int round = 1; round <= im.opts.rounds; ++round) {
      RelabelResult rel = im.runRelabel(round, teacher, emit);
      PhaseResult rel_phase;
      rel_phase.phase = relabelPhase(round);
      rel_phase.dir = rel.dir;
      rel_phase.complete = true;
      rel_phase.compute_seconds = rel.seconds;
      if (rel.tr_score >= 0) rel_phase.tr_scores.emplace_back(rel.k, rel.tr_score);
      result.relabels.push_back(rel);
      record(rel_phase);
      if (!keep_going) return finish(false);
      const std::string student_phase = studentPhase(round);
      PhaseResult student = im.trainPhase(student_phase, round, &result.relabels.back().pairs,
                                          rel.pairs_file, rel.labels_file, emit);
      if (student.complete) consider(student);
      record(student);
      if (!student.complete || !keep_going) return finish(false);
      if (im.opts.stop_on_validation_tr && round < im.opts.rounds &&
          !(student.validation_tr > teacher.validation_tr)) {
        result.stopped_by_rule = student_phase + ": validation TR@1 " +
                                 formatDouble(student.validation_tr) + ", not above " +
                                 teacher.phase + "'s " + formatDouble(teacher.validation_tr);
        im.log("pipeline: stopping rule: " + result.stopped_by_rule + "; no further round");
        break;
      }
      teacher = student;  // the student's encoder relabels the next round
    }
    return finish(true);
  };
  try {
    return phases();
  } catch (const std::exception& e) {
    // Recorded where a script looks (roslaunch does not pass on the node's exit status).
    try {
      im.writeSummary(result, "failed", secondsSince(t0), e.what());
      im.announce(std::string("failed: ") + e.what());
    } catch (const std::exception&) {  // the original error matters more
    }
    throw;
  }
}

std::vector<std::string> Pipeline::phaseNames() const {
  std::vector<std::string> out = {TEACHER_PHASE};
  for (int r = 1; r <= impl_->opts.rounds; ++r) {
    out.push_back(relabelPhase(r));
    out.push_back(studentPhase(r));
  }
  return out;
}

ExperimentConfig Pipeline::trainerConfig(const std::string& phase) const {
  return impl_->phaseConfig(phase);
}

RelabelRequest Pipeline::relabelRequest(int round) const { return impl_->relabelRequest(round); }
const PipelineOptions& Pipeline::options() const { return impl_->opts; }
const DemoDataset& Pipeline::dataset() const { return *impl_->dataset; }

}  // namespace ssosil_learning
