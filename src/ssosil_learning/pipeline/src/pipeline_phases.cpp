// Pipeline::Impl's phases: training a teacher or student, relabelling, and a worker's share.
#include "pipeline_impl.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/retrieval_report.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

using detail::Clock;
using detail::emitScores;

// A worker but worker 0: trains each phase worker 0 announces, writes nothing itself.
PipelineResult Pipeline::Impl::follow(
    const std::function<bool(const PipelineProgress&)>& progress) {
  const auto t0 = Clock::now();
  PipelineResult result;
  for (;;) {
    // The same `last` as worker 0's announce(): read, it may end.
    const std::string phase = followWorker0(*group, "next", "", true);
    if (phase == "done") break;
    if (phase.rfind("failed", 0) == 0) throw LearningError("pipeline: worker 0 " + phase);
    if (relabelRound(phase) > 0) {
      RelabelHooks rh;
      rh.log = hooks.log;
      rh.group = group;
      const RelabelResult r = relabel(relabelRequest(relabelRound(phase)), *dataset, labels, rh);
      log(phase + ": worker " + std::to_string(workerRank(*group)) + " embedded and searched " +
          "its share (" + std::to_string(r.num_pairs) + " pseudo-pairs)");
      continue;
    }
    const ExperimentConfig cfg = phaseConfig(phase);
    const int round = trainerRound(phase);
    TrainerHooks th;
    th.log = hooks.log;
    th.git_commit = hooks.git_commit;
    th.group = group;
    Trainer trainer(cfg, dataset, labels, th);
    // Worker 0 wrote this round's pseudo-pairs before it announced the student.
    if (round > 0)
      trainer.setPseudoPairs(loadRelabelResult(relabelDir(opts.dir, round), *dataset).pairs);
    log(phase + ": worker " + std::to_string(workerRank(*group)) + " from step " +
        std::to_string(trainer.currentStep()));
    trainer.run([&](const StepMetrics& m) {
      PipelineProgress p{phase, round, "step", &m, nullptr, ""};
      return !progress || progress(p);
    });
    PhaseResult r;
    r.phase = phase;
    r.dir = absolutePath(cfg.run_dir);
    r.step = trainer.currentStep();
    r.complete = r.step == cfg.steps;
    result.phases.push_back(r);
  }
  result.complete = true;
  result.seconds = secondsSince(t0);
  result.summary_file =
      absolutePath((fs::path(opts.dir) / PIPELINE_SUMMARY_FILE).string());  // worker 0's
  return result;
}

// Trains "teacher" or "student_<r>"; returns an incomplete result when stopped.
PhaseResult Pipeline::Impl::trainPhase(
    const std::string& phase, int round,
    const std::vector<std::pair<std::size_t, std::size_t>>* pseudo_pairs,
    const std::string& pairs_file, const std::string& labels_file,
    const std::function<bool(const PipelineProgress&)>& emit) {
  ExperimentConfig cfg = phaseConfig(phase);
  if (!labels_file.empty()) cfg.labels_file = labels_file;  // a pseudo-labelled round's
  if (auto done = finishedPhase(phase, cfg.steps)) {
    PipelineProgress p{
        phase,   round,   "skipped",
        nullptr, nullptr, phase + ": already trained (" + std::to_string(done->step) + " steps)"};
    emit(p);
    return *done;
  }
  const auto t0 = Clock::now();
  PhaseResult result;
  result.phase = phase;
  result.dir = absolutePath(cfg.run_dir);
  bool stopped = false;
  announce(phase);
  {
    TrainerHooks th;
    th.log = hooks.log;
    th.git_commit = hooks.git_commit;
    th.group = group;
    Trainer trainer(cfg, dataset, labels_file.empty() ? labels : LabelSet::load(labels_file), th);
    // Pseudo-pairs are not in checkpoints: set them on every (re)start.
    if (pseudo_pairs) trainer.setPseudoPairs(*pseudo_pairs);
    PipelineProgress start{
        phase,
        round,
        "start",
        nullptr,
        nullptr,
        phase + ": training from step " + std::to_string(trainer.currentStep()) + " to " +
            std::to_string(cfg.steps) + " in " + result.dir +
            (pseudo_pairs ? ", " + std::to_string(pseudo_pairs->size()) + " pseudo-pairs"
                          : std::string())};
    if (!emit(start)) stopped = true;
    if (!stopped && trainer.currentStep() < cfg.steps) {
      trainer.run([&](const StepMetrics& m) {
        PipelineProgress p{phase, round, "step", &m, nullptr, ""};
        if (!emit(p)) stopped = true;
        return !stopped;
      });
    }
    result.step = trainer.currentStep();
    if (trainer.currentStep() < cfg.steps) stopped = true;
  }  // the trainer (and its frames) go before the evaluation
  try {
    const Embedder latest(cfg.run_dir, cfg.threads);
    result.checkpoint = absolutePath(latest.checkpointDir());
  } catch (const CheckpointError&) {
    if (!stopped) throw;  // stopped before the first step: no checkpoint yet
  }
  if (stopped) {
    PipelineProgress p{
        phase,
        round,
        "stopped",
        nullptr,
        nullptr,
        phase + ": stopped at step " + std::to_string(result.step) + "; run again to resume"};
    emit(p);
    return result;
  }

  // TR of the new encoder over every dataset demo, and its embeddings for t-SNE.
  const std::vector<int>& tasks = evaluationTasks();
  if (!tasks.empty()) {
    const EncoderScores s =
        evaluateEncoder(result.checkpoint, *dataset, tasks, opts.report_ks, {}, cfg.threads);
    result.tr_scores = s.tr_scores;
    writeEmbeddingsCsv((fs::path(cfg.run_dir) / "embeddings.csv").string(), *dataset, s.episodes,
                       s.embeddings, s.dim, &labels, tasks);
  }
  result.compute_seconds = readCheckpointMeta(result.checkpoint).compute_seconds;
  result.complete = true;
  result.validation_tr = validationTr(result);

  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "phase" << YAML::Value << phase;
  y << YAML::Key << "round" << YAML::Value << round;
  y << YAML::Key << "complete" << YAML::Value << true;
  y << YAML::Key << "step" << YAML::Value << result.step;
  y << YAML::Key << "checkpoint" << YAML::Value << result.checkpoint;
  y << YAML::Key << "config" << YAML::Value
    << absolutePath((fs::path(cfg.run_dir) / RUN_CONFIG_FILE).string());
  y << YAML::Key << "seed" << YAML::Value << cfg.seed;
  y << YAML::Key << "dataset_dir" << YAML::Value << absolutePath(dataset->dir());
  y << YAML::Key << "dataset_fingerprint" << YAML::Value << dataset->fingerprint();
  y << YAML::Key << "labels_file" << YAML::Value << cfg.labels_file;
  if (pseudo_pairs) {
    y << YAML::Key << "pseudo_pairs" << YAML::Value << pairs_file;
    y << YAML::Key << "num_pseudo_pairs" << YAML::Value << pseudo_pairs->size();
  }
  y << YAML::Key << "tr_scores" << YAML::Value
    << YAML::Comment("every dataset demo; evaluation only");
  emitScores(y, result.tr_scores);
  if (result.validation_tr >= 0)
    y << YAML::Key << "validation_tr1" << YAML::Value << formatDouble(result.validation_tr);
  y << YAML::Key << "embeddings" << YAML::Value << (tasks.empty() ? "" : "embeddings.csv");
  y << YAML::Key << "compute_seconds" << YAML::Value << formatDouble(result.compute_seconds);
  y << YAML::Key << "seconds_this_run" << YAML::Value << formatDouble(secondsSince(t0));
  y << YAML::Key << "git_commit" << YAML::Value << hooks.git_commit;
  y << YAML::Key << "created" << YAML::Value << utcNow();
  y << YAML::EndMap;
  writeFileAtomically((fs::path(cfg.run_dir) / PHASE_FILE).string(), std::string(y.c_str()) + "\n");
  std::string scores;
  for (const auto& [k, v] : result.tr_scores)
    scores += " TR@" + std::to_string(k) + " " + formatDouble(v);
  PipelineProgress p{phase,
                     round,
                     "done",
                     nullptr,
                     nullptr,
                     phase + ": done at step " + std::to_string(result.step) +
                         (scores.empty() ? std::string() : "," + scores)};
  emit(p);
  return result;
}

RelabelResult Pipeline::Impl::runRelabel(int round, const PhaseResult& teacher,
                                         const std::function<bool(const PipelineProgress&)>& emit) {
  const std::string phase = relabelPhase(round);
  const std::string dir = relabelDir(opts.dir, round);
  const RelabelRequest request = relabelRequest(round);
  if (relabelComplete(dir)) {
    RelabelResult done = loadRelabelResult(dir, *dataset);
    if (done.k == request.k && done.teacher_checkpoint == absolutePath(teacher.checkpoint)) {
      PipelineProgress p{
          phase,
          round,
          "skipped",
          nullptr,
          &done,
          phase + ": already made (" + std::to_string(done.num_pairs) + " pseudo-pairs)"};
      emit(p);
      return done;
    }
    log(phase + ": " + dir + " was made with another teacher or k; relabelling again");
  }
  PipelineProgress start{phase,   round,   "start",
                         nullptr, nullptr, phase + ": relabelling with " + teacher.checkpoint};
  emit(start);
  RelabelHooks rh;
  rh.log = hooks.log;
  rh.git_commit = hooks.git_commit;
  // Ground truth (evaluation only) is read once per pipeline and handed over.
  rh.true_tasks = [this](const DemoDataset&) { return evaluationTasks(); };
  announce(phase);  // the other workers embed and search their shares
  rh.group = group;
  RelabelResult r = relabel(request, *dataset, labels, rh);
  std::ostringstream msg;
  msg << phase << ": " << r.num_pairs << " pseudo-pairs, TR@" << r.k << " "
      << (r.tr_score < 0 ? std::string("n/a") : formatDouble(r.tr_score)) << ", "
      << formatDouble(r.seconds) << " s";
  PipelineProgress done{phase, round, "done", nullptr, &r, msg.str()};
  emit(done);
  return r;
}

}  // namespace ssosil_learning
