#pragma once

#include <string>
#include <vector>

#include "ssosil_learning/distributed/workers.h"
#include "ssosil_learning/pipeline/pipeline.h"

namespace ssosil_learning {

// Parameters of learner_node (private namespace).
struct LearnerNodeOptions {
  std::string config;              // trainer YAML (config/<env>.yaml)
  std::string dataset;             // demo bag directory (required)
  std::string labels;              // labels file; empty = make a split into run_dir/labels.yaml
  double labelled_fraction = 1.0;  // for the split made when `labels` is empty
  int split_seed = 0;
  std::vector<int> held_out_tasks;
  std::string run_dir;  // pipeline dir (required): teacher/, relabel_round_<r>/, student_<r>/
  int steps = 0;        // steps of every training phase unless ~teacher_steps, ~student_steps
  int seed = -1;        // -1 = the config's
  std::string env;  // the dataset's env, over the config's (a scene recipe); empty = the config's
  int threads = 0;  // torch threads of training; 0 = the config's
  // Every pipeline setting (visitPipelineSettings: ~rounds, ~k, ~selection, ...), the
  // pipeline's defaults where a parameter is unset; dir is ~run_dir.
  PipelineOptions pipeline;
  std::vector<std::string> overrides;  // "key=value" trainer config overrides
  // ~student_overrides: pipeline.student_overrides, the same for the students only.
  bool report = true;            // retrieval report + t-SNE into run_dir/report
  double progress_period = 2.0;  // s between progress messages and log lines
  bool exit_when_done = true;    // false: stay up (e.g. for /relabel) after training
  // ~workers, ~rank, ~store, ~store_timeout: data-parallel training phases (pipeline.h).
  DistributedOptions distributed;

  void validate() const;  // throws ConfigError naming the parameter
};

}  // namespace ssosil_learning
