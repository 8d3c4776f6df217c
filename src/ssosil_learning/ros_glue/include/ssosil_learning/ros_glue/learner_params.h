#pragma once

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "ssosil_learning/distributed/workers.h"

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
  int rounds = 1;       // students trained in turn after the teacher; 0 = the teacher only
  int k = 10;           // neighbours per unlabelled demo in the pipeline's relabels
  int steps = 0;        // steps of every training phase; 0 = the config's
  int seed = -1;        // -1 = the config's
  std::string env;  // the dataset's env, over the config's (a scene recipe); empty = the config's
  int threads = 0;  // torch threads of training; 0 = the config's
  std::string index = "flat";             // kNN index of the pipeline's relabels
  std::string neighbours = "unlabelled";  // relabel neighbour pool (relabeler.h)
  std::string selection = "knn";          // which neighbours become pairs (pair_selection.h)
  double min_confidence = 0.0;
  int label_clusters = 0;  // pseudo-labels from round 2 (pipeline.h); the /relabel service: off
  bool stop_on_validation_tr = false;          // the pipeline's stopping rule (pipeline.h)
  bool warm_start = false;                     // students start from their teacher (pipeline.h)
  std::vector<std::string> overrides;          // "key=value" trainer config overrides
  std::vector<std::string> student_overrides;  // the same, students only, after overrides
  bool report = true;                          // retrieval report + t-SNE into run_dir/report
  double progress_period = 2.0;                // s between progress messages and log lines
  bool exit_when_done = true;                  // false: stay up (e.g. for /relabel) after training
  // ~workers, ~rank, ~store, ~store_timeout: data-parallel training phases (pipeline.h).
  DistributedOptions distributed;

  void validate() const;  // throws ConfigError naming the parameter
};

// A worker node of a data-parallel learner (~options_from names the learner whose
// parameters it shares; its own ~rank says which worker it is) reads them from there.
LearnerNodeOptions loadLearnerNodeOptions(const ros::NodeHandle& pnh);

}  // namespace ssosil_learning
