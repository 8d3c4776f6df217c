#include "ssosil_learning/pipeline/learner.h"

#include <filesystem>
#include <utility>

#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/eval/retrieval_report.h"
#include "ssosil_learning/model/checkpoint_files.h"
#include "ssosil_learning/pipeline/run_labels.h"
#include "ssosil_learning/pipeline/run_layout.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

Learner::Learner(LearnerNodeOptions options, LearnerPort& port)
    : options_(std::move(options)), port_(port) {
  // "data/x/../runs" from the launch default reads better as "data/runs".
  options_.run_dir = fs::weakly_canonical(options_.run_dir).string();
  config_ = loadExperimentConfig(options_.config);
  config_.dataset_dir = options_.dataset;
  if (options_.seed >= 0) config_.seed = static_cast<unsigned>(options_.seed);
  if (!options_.env.empty()) config_.env = options_.env;
  if (options_.threads > 0) config_.threads = options_.threads;
  for (const std::string& o : options_.overrides) applyOverride(config_, o);
  config_.plot_script = "";  // the trainer finds scripts/plot_losses.py
  pipeline_options_ = options_.pipeline;
  pipeline_options_.dir = options_.run_dir;
  pipeline_options_.validate();
  git_commit_ = sourceGitCommit();
}

std::string Learner::phase() const {
  std::lock_guard<std::mutex> lock(state_mutex_);
  return phase_;
}

void Learner::setPhase(const std::string& phase) {
  std::lock_guard<std::mutex> lock(state_mutex_);
  phase_ = phase;
}

// The labels file: given, made here (worker 0) or waited for (run_labels.h).
std::string Learner::labelsFile(const DemoDataset& dataset) {
  RunLabels r;
  r.given = options_.labels;
  r.run_dir = options_.run_dir;
  r.split.seed = static_cast<std::uint32_t>(options_.split_seed);
  r.split.labelled_fraction = options_.labelled_fraction;
  r.split.held_out_tasks = options_.held_out_tasks;
  r.rank = options_.distributed.rank;
  r.timeout_s = options_.distributed.timeout_s;
  return runLabelsFile(
      r, dataset, [this] { return stop_.load(); },
      [this](const std::string& line) { port_.info(line); });
}

void Learner::run() {
  port_.phase("loading", "");
  try {
    // The run dir is made only once the dataset and labels are known good, so a mistyped
    // dataset:= leaves nothing behind (the run_dir default is derived from it).
    auto dataset = std::make_shared<const DemoDataset>(DemoDataset::load(options_.dataset));
    port_.info(std::to_string(dataset->numEpisodes()) + " demos of " + dataset->env() + " (" +
               std::to_string(dataset->imageWidth()) + "x" +
               std::to_string(dataset->imageHeight()) + ") from " + options_.dataset);
    config_.labels_file = labelsFile(*dataset);
    const LabelSet labels = LabelSet::load(config_.labels_file);
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      dataset_ = dataset;
      labels_ = std::make_unique<LabelSet>(labels);
    }
    PipelineHooks hooks;
    hooks.log = [this](const std::string& line) { port_.info(line); };
    hooks.git_commit = git_commit_;
    hooks.distributed = options_.distributed;
    Pipeline pipeline(config_, pipeline_options_, dataset, labels, hooks);
    ProgressThrottle throttle(options_.progress_period);
    const PipelineResult result = pipeline.run([&](const PipelineProgress& p) {
      setPhase(p.phase);
      if (p.event == "step" && p.metrics) {
        if (throttle.due(*p.metrics)) {
          port_.progress(*p.metrics, p.phase);
          port_.info(formatMetrics(*p.metrics));
        }
      } else {
        if (!p.message.empty()) port_.info(p.message);
        port_.phase(p.phase, p.message);
      }
      return !stop_ && port_.keepGoing();
    });
    if (!result.complete) {
      port_.warn("stopped; the same launch resumes from " + options_.run_dir);
      setPhase("stopped");
    } else {
      port_.info("pipeline complete in " + formatFixed(result.seconds, 1) + " s; summary " +
                 result.summary_file);
      setPhase("report");
      if (options_.report && options_.distributed.rank == 0) writeReport(pipeline.dataset());
      setPhase("done");
    }
    port_.phase(phase(), "");
  } catch (const std::exception& e) {
    port_.error(std::string("FAILED: ") + e.what());
    failed_ = true;
    setPhase("failed");
    port_.phase("failed", e.what());
  }
  training_ = false;
  finished_ = true;
}

// TR table and t-SNE picture of every trained encoder (evaluation-only ground truth).
void Learner::writeReport(const DemoDataset& dataset) {
  try {
    const std::vector<int> tasks = readTrueTasks(dataset);
    RetrievalReportOptions ro;
    ro.out_dir = reportDir(options_.run_dir);
    ro.ks = pipeline_options_.report_ks;
    ro.threads = config_.threads;
    ro.git_commit = git_commit_;
    const RetrievalReport r =
        writeRetrievalReport(pipelineReportEntries(options_.run_dir), dataset, tasks, ro);
    port_.info("retrieval report " + r.markdown_file +
               (r.tsne_error.empty() ? "" : " (" + r.tsne_error + ")"));
  } catch (const std::exception& e) {
    port_.warn(std::string("no retrieval report: ") + e.what());
  }
}

LearnerRelabel Learner::relabel(int k, int round) {
  LearnerRelabel res;
  if (training_) {
    res.message = "refused: the learner is busy (phase '" + phase() +
                  "'); call relabel when the pipeline has finished (launch with "
                  "exit_when_done:=false to keep the node up)";
    port_.warn("relabel " + res.message);
    return res;
  }
  std::unique_lock<std::mutex> busy(relabel_mutex_, std::try_to_lock);
  if (!busy.owns_lock()) {
    res.message = "refused: another relabel is running";
    return res;
  }
  std::shared_ptr<const DemoDataset> dataset;
  LabelSet labels;
  {
    std::lock_guard<std::mutex> lock(state_mutex_);
    if (!dataset_ || !labels_) {
      res.message = "refused: no dataset is loaded (" + phase_ + ")";
      return res;
    }
    dataset = dataset_;
    labels = *labels_;
  }
  try {
    if (round < 0) throw ConfigError("round must be >= 0, got " + std::to_string(round));
    RelabelRequest request;
    static_cast<RelabelSettings&>(request) = pipeline_options_;
    request.k = k;
    request.label_clusters = 0;  // the service pairs only
    request.round = round == 0 ? nextRound() : round;
    request.threads = config_.threads;
    request.out_dir = relabelDir(options_.run_dir, request.round);
    request.teacher_checkpoint = relabellingRunDir(options_.run_dir, request.round);
    request.report_ks = pipeline_options_.report_ks;
    RelabelHooks hooks;
    hooks.log = [this](const std::string& line) { port_.info(line); };
    hooks.git_commit = git_commit_;
    hooks.true_tasks = readTrueTasks;  // the TR scores only
    res.result = ssosil_learning::relabel(request, *dataset, labels, hooks);
    const RelabelResult& r = res.result;
    res.success = true;
    res.message = "round " + std::to_string(r.round) + ": " + std::to_string(r.num_pairs) +
                  " pseudo-pairs for " + std::to_string(r.num_unlabelled) +
                  " unlabelled demos into " + r.dir;
    port_.info("relabel " + res.message + " (TR@" + std::to_string(r.k) + " " +
               formatFixed(r.tr_score, 3) + ", " + formatFixed(r.seconds, 2) + " s)");
  } catch (const std::exception& e) {
    res.message = std::string("refused: ") + e.what();
    port_.warn("relabel " + res.message);
  }
  return res;
}

// The round after the latest trained encoder: 1 + the number of finished students.
int Learner::nextRound() const {
  int r = 1;
  while (hasCheckpoint(relabellingRunDir(options_.run_dir, r + 1))) ++r;
  return r;
}

}  // namespace ssosil_learning
