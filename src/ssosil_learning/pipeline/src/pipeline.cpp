#include "ssosil_learning/pipeline/pipeline.h"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/ground_truth.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/relabel/relabel_settings.h"
#include "ssosil_learning/relabel/retrieval_report.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

void emitScores(YAML::Emitter& y, const std::vector<std::pair<int, double>>& scores) {
  y << YAML::BeginMap;
  for (const auto& [k, s] : scores) y << YAML::Key << k << YAML::Value << formatDouble(s);
  y << YAML::EndMap;
}

std::vector<std::pair<int, double>> readScores(const YAML::Node& n) {
  std::vector<std::pair<int, double>> out;
  if (n && n.IsMap())
    for (const auto& kv : n) out.emplace_back(kv.first.as<int>(), kv.second.as<double>());
  return out;
}

}  // namespace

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

  void init() {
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
      log("the labels (" +
          (base.labels_file.empty() ? std::string("in memory") : base.labels_file) +
          ") leave no unlabelled demo: the teacher trains and the " + std::to_string(opts.rounds) +
          " relabel round(s) are skipped");
      opts.rounds = 0;
    }
    // The workers must agree on everything that shapes the results: the dir's signature.
    if (hooks.distributed.enabled()) group = joinWorkers(hooks.distributed, signature());
  }

  // A worker but worker 0: trains each phase worker 0 announces, writes nothing itself.
  PipelineResult follow(const std::function<bool(const PipelineProgress&)>& progress) {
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

  ExperimentConfig phaseConfig(const std::string& phase) const {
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

  RelabelRequest relabelRequest(int round) const {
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
  std::string signature() const {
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

  void checkDir() const {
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

  void writeSummary(const PipelineResult& result, const std::string& status, double seconds,
                    const std::string& error = "") const {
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
  void emitLabelsUsed(YAML::Emitter& y) const {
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
    const std::vector<int> unpaired =
        labels.unpairedTasks(numTasksForLabels(dataset->env(), labels));
    y << YAML::Key << "unpaired_tasks" << YAML::Value << YAML::Flow << unpaired;
    y << YAML::EndMap;
  }

  // The validation demos' tasks by episode (-1 elsewhere): labels the user gave, not the
  // evaluation's ground truth.
  std::vector<int> validationTasks() const {
    std::vector<int> tasks(dataset->numEpisodes(), -1);
    for (const auto& v : labels.validation) {
      const long e = dataset->findEpisode(v.file);
      if (e >= 0) tasks[static_cast<std::size_t>(e)] = v.task_id;
    }
    return tasks;
  }

  double validationTr(const PhaseResult& phase) const {
    if (labels.validation.size() < 2 || phase.checkpoint.empty()) return -1.0;
    const EncoderScores s =
        evaluateEncoder(phase.checkpoint, *dataset, validationTasks(), {1}, {}, base.threads);
    if (s.tr_scores.empty()) return -1.0;
    log(phase.phase + ": TR@1 among the " + std::to_string(s.episodes.size()) +
        " validation demos " + formatDouble(s.tr_scores.front().second));
    return s.tr_scores.front().second;
  }

  const std::vector<int>& evaluationTasks() {
    if (true_tasks) return *true_tasks;
    true_tasks.emplace();
    try {
      if (hooks.true_tasks)
        *true_tasks = hooks.true_tasks(*dataset);
      else if (!dataset->dir().empty())
        *true_tasks = readTrueTasks(*dataset);
      if (!true_tasks->empty() && true_tasks->size() != dataset->numEpisodes()) true_tasks->clear();
    } catch (const std::exception& e) {
      log(std::string("pipeline: no ground truth (") + e.what() + "): TR scores are skipped");
      true_tasks->clear();
    }
    return *true_tasks;
  }

  std::optional<PhaseResult> finishedPhase(const std::string& phase, std::int64_t steps) const {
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

  // Trains "teacher" or "student_<r>"; returns an incomplete result when stopped.
  PhaseResult trainPhase(const std::string& phase, int round,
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
    writeFileAtomically((fs::path(cfg.run_dir) / PHASE_FILE).string(),
                        std::string(y.c_str()) + "\n");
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

  RelabelResult runRelabel(int round, const PhaseResult& teacher,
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
};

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
