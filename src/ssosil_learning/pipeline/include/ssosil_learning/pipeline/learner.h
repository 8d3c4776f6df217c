#pragma once
// The learner as learner_node runs it, without ROS: the pipeline (teacher -> relabel ->
// student rounds) on a demo dataset with the labels of the run (given, made or waited for),
// its progress and phases through a port, the retrieval report at the end, and relabel
// calls once no training runs. run() is meant for a worker thread; relabel() and the
// getters for another.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/pipeline/learner_options.h"
#include "ssosil_learning/pipeline/pipeline.h"

namespace ssosil_learning {

class LearnerPort {
 public:
  virtual ~LearnerPort() = default;
  virtual void info(const std::string& text) = 0;
  virtual void warn(const std::string& text) = 0;
  virtual void error(const std::string& text) = 0;
  // A training step's metrics (at most every ~progress_period s), and each phase change.
  virtual void progress(const StepMetrics& metrics, const std::string& phase) = 0;
  virtual void phase(const std::string& phase, const std::string& message) = 0;
  // False once the process shuts down.
  virtual bool keepGoing() = 0;
};

// A relabel call's answer: refused (success false, message says why) or its result.
struct LearnerRelabel {
  bool success = false;
  std::string message;
  RelabelResult result;
};

class Learner {
 public:
  // Loads the trainer config and applies the options to it; throws ConfigError.
  Learner(LearnerNodeOptions options, LearnerPort& port);

  // The pipeline, then the report; failures go to the port and failed(). Resumable: a
  // second run() of the same run dir picks up where the first stopped.
  void run();
  void stop() { stop_ = true; }  // run() returns at the next step, resumable

  // Pairs for round `round` (0: the next one) with `k` neighbours per unlabelled demo;
  // refused while the pipeline runs, before the dataset is loaded and beside another call.
  LearnerRelabel relabel(int k, int round);

  const LearnerNodeOptions& options() const { return options_; }
  bool finished() const { return finished_; }
  bool failed() const { return failed_; }
  std::string phase() const;

 private:
  std::string labelsFile(const DemoDataset& dataset);
  void writeReport(const DemoDataset& dataset);
  void setPhase(const std::string& phase);
  int nextRound() const;

  LearnerNodeOptions options_;
  LearnerPort& port_;
  ExperimentConfig config_;
  PipelineOptions pipeline_options_;
  std::string git_commit_;
  mutable std::mutex state_mutex_;  // dataset_, labels_, phase_
  std::shared_ptr<const DemoDataset> dataset_;
  std::unique_ptr<LabelSet> labels_;
  std::string phase_ = "loading";
  std::mutex relabel_mutex_;
  std::atomic<bool> training_{true};  // loading or running the pipeline
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> failed_{false};
};

}  // namespace ssosil_learning
