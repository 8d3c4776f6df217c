#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/relabel/relabeler.h"
#include "ssosil_learning/train/trainer.h"

namespace ssosil_learning {

class DemoDataset;
struct LabelSet;

// Teacher -> relabel -> student rounds (teacher, relabel, student, iterate), torch-free to callers.
// Its directory (names in run_layout.h):
//
//   <dir>/pipeline.yaml        settings, resolved teacher config, dataset, phases and TR, time
//   <dir>/teacher/             Trainer run dir (phase "teacher"): checkpoints, metrics.csv,
//                              embeddings.csv (every dataset demo), phase.yaml (TR, time)
//   <dir>/relabel_round_1/     pseudo-pairs from the teacher's encoder (relabeler.h)
//   <dir>/student_1/           phase "student_1": a fresh model (seed = config.seed + 1) on
//                              labelled batches (imitation + contrastive, + self-supervised if
//                              configured, as the teacher) and pseudo-pair batches
//                              (imitation only, weight loss.pseudo_pair_weight)
//   <dir>/relabel_round_2/     pseudo-pairs from student_1's encoder, the next teacher
//   <dir>/student_2/ ...
//
// A phase is finished when its phase.yaml exists (written after its last checkpoint and its
// TR scores). Re-running skips finished phases, resumes an interrupted training phase from
// its latest checkpoint (pseudo-pairs are reloaded from relabel_round_<r>/) and redoes an
// incomplete relabel. Raising `rounds` continues a finished pipeline; changing anything else
// that shapes the results (config, k, steps, index, dataset, labels) is refused: use a new dir.
// The relabel settings (relabel_settings.h) are every round's, except that label_clusters
// applies from round 2 on (round 1's teacher, trained on the few labels alone, embeds too
// poorly to cluster by): the round's student then trains on those labels, `selection`
// pairing the demos left unlabelled.
struct PipelineOptions : RelabelSettings {
  std::string dir;        // required
  int rounds = 1;         // students trained in turn; 0 = the teacher only
  int teacher_steps = 0;  // 0: config.steps
  int student_steps = 0;  // 0: config.steps
  // Stopping rule: end the rounds once a student's TR@1 on the labelled validation demos
  // (the labels file's validation section) is no better than its teacher's; `rounds` is then
  // the most rounds. Needs 2 or more validation demos.
  bool stop_on_validation_tr = false;
  // Each student starts from the weights of the encoder that relabelled its round (the
  // teacher, then the previous student) instead of from scratch.
  bool warm_start = false;
  // "key=value" config overrides of the students only, applied after the config (the
  // teacher trains on the config as given), e.g. a weaker view loss once pseudo-pairs cover
  // every demo.
  std::vector<std::string> student_overrides;
  std::vector<int> report_ks = {1, 10, 50, 100, 200};  // TR@k after every phase

  void validate() const;  // throws ConfigError naming the field
};

// Calls f(name, field, help) for every setting a user chooses (S: PipelineOptions or a const
// one), the pipeline's own then the relabel settings; as visitRelabelSettings(). dir,
// student_overrides and report_ks are not among them (each tool names them its own way).
template <class S, class F>
void visitPipelineSettings(S& o, F&& f) {
  f("rounds", o.rounds, "students trained in turn; 0: the teacher only");
  f("teacher_steps", o.teacher_steps, "training steps of the teacher; 0: the config's steps");
  f("student_steps", o.student_steps, "training steps of each student; 0: the config's steps");
  f("stop_on_validation_tr", o.stop_on_validation_tr,
    "end the rounds (at most `rounds`) once a student's TR@1 on the labels file's validation "
    "demos is no better than its teacher's");
  f("warm_start", o.warm_start,
    "each student starts from the weights of the encoder that relabelled its round (default: "
    "from scratch)");
  using Relabel = std::conditional_t<std::is_const_v<S>, const RelabelSettings, RelabelSettings>;
  visitRelabelSettings(static_cast<Relabel&>(o), f);
}

struct PipelineProgress {
  std::string phase;  // "teacher", "relabel_round_1", "student_1", ...
  int round = 0;      // 0 for the teacher
  // "start", "step" (training), "done", "skipped" (already finished), "stopped"
  std::string event;
  const StepMetrics* metrics = nullptr;    // "step" events
  const RelabelResult* relabel = nullptr;  // relabel "done" / "skipped"
  std::string message;                     // one line for a log (empty for "step")
};

struct PhaseResult {
  std::string phase;
  std::string dir;
  bool complete = false;
  bool skipped = false;    // finished by an earlier run
  std::string checkpoint;  // latest checkpoint directory (training phases)
  std::int64_t step = 0;
  double compute_seconds = 0.0;  // training time over all resumes, or the relabel's time
  // (k, TR@k) over every dataset demo (training phases) or the relabel's TR; empty without
  // ground truth.
  std::vector<std::pair<int, double>> tr_scores;
  // Training phases: TR@1 among the labelled validation demos (uses their labels only, so
  // the stopping rule may read it); -1 with fewer than 2 validation demos.
  double validation_tr = -1.0;
};

struct PipelineResult {
  bool complete = false;  // every phase finished; false when the progress callback stopped it
  std::vector<PhaseResult> phases;
  std::vector<RelabelResult> relabels;  // pairs included
  std::string stopped_by_rule;          // why the stopping rule ended the rounds, else empty
  // The policy to use. With the stopping rule (which reads the validation labels anyway):
  // the student with the highest validation TR@1 (the earlier on a tie; students only,
  // since the teacher imitates only the labelled demos however well it retrieves).
  // Without it, the last phase trained (the teacher without rounds): no label beyond the
  // labelled ones decides anything, so the labelled fraction is the run's whole budget.
  std::string selected;
  std::string summary_file;  // <dir>/pipeline.yaml
  double seconds = 0.0;      // this call
};

struct PipelineHooks {
  std::function<void(const std::string&)> log;  // phase boundaries and trainer notes
  std::string git_commit = "unknown";
  // Evaluation only (TR scores): see RelabelHooks::true_tasks.
  std::function<std::vector<int>(const DemoDataset&)> true_tasks;
  // Data-parallel training phases: worker 0 runs the pipeline (relabels, evaluates, writes
  // every file); the other workers join it in each training phase it trains and return when
  // it is done. `dir` must be one directory all of them read.
  DistributedOptions distributed;
};

class Pipeline {
 public:
  // Loads config.dataset_dir and config.labels_file. Throws ConfigError, DataError.
  Pipeline(const ExperimentConfig& config, const PipelineOptions& options,
           const PipelineHooks& hooks = {});
  // With a dataset already in memory (tests, the learner node).
  Pipeline(const ExperimentConfig& config, const PipelineOptions& options,
           std::shared_ptr<const DemoDataset> dataset, const LabelSet& labels,
           const PipelineHooks& hooks = {});
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Runs (or continues) every phase. `progress` sees every phase event and every training
  // step; returning false stops after the current step (the trainer checkpoints) or after
  // the current relabel. Throws what Trainer and relabel() throw, and ConfigError when `dir`
  // was made with other settings.
  PipelineResult run(const std::function<bool(const PipelineProgress&)>& progress = {});

  // "teacher", "relabel_round_1", "student_1", ... in order.
  std::vector<std::string> phaseNames() const;
  // The resolved ExperimentConfig of "teacher" or "student_<r>".
  ExperimentConfig trainerConfig(const std::string& phase) const;
  // The relabel request of round r.
  RelabelRequest relabelRequest(int round) const;
  const PipelineOptions& options() const;
  const DemoDataset& dataset() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssosil_learning
