#include "ssosil_learning/ros_glue/learner_params.h"

#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/relabel/pair_selection.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

void LearnerNodeOptions::validate() const {
  if (config.empty()) throw ConfigError("~config (trainer YAML) is required");
  if (dataset.empty()) throw ConfigError("~dataset (demo bag directory) is required");
  if (run_dir.empty()) throw ConfigError("~run_dir is required");
  if (!(labelled_fraction > 0.0 && labelled_fraction <= 1.0))
    throw ConfigError("~labelled_fraction must be in (0, 1], got " +
                      std::to_string(labelled_fraction));
  if (rounds < 0) throw ConfigError("~rounds must be >= 0 (0 = the teacher only)");
  if (k <= 0) throw ConfigError("~k must be > 0, got " + std::to_string(k));
  if (steps < 0) throw ConfigError("~steps must be >= 0 (0 = the config's)");
  if (threads < 0) throw ConfigError("~threads must be >= 0 (0 = the config's)");
  if (!isKnnIndex(index))
    throw ConfigError(std::string("~index must be ") + KNN_INDEX_NAMES + ", got '" + index + "'");
  if (neighbours != "unlabelled" && neighbours != "training")
    throw ConfigError("~neighbours must be 'unlabelled' or 'training', got '" + neighbours + "'");
  if (!isPairSelection(selection))
    throw ConfigError(std::string("~selection must be ") + PAIR_SELECTION_NAMES + ", got '" +
                      selection + "'");
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0))
    throw ConfigError("~min_confidence must be in [0, 1], got " + std::to_string(min_confidence));
  if (label_clusters < 0)
    throw ConfigError("~label_clusters must be >= 0, got " + std::to_string(label_clusters));
  if (!(progress_period > 0.0)) throw ConfigError("~progress_period must be > 0");
  try {
    distributed.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("~workers, ~rank, ~store: ") + e.what());
  }
}

LearnerNodeOptions loadLearnerNodeOptions(const ros::NodeHandle& own) {
  std::string options_from;
  own.param("options_from", options_from, options_from);
  const ros::NodeHandle pnh = options_from.empty() ? own : ros::NodeHandle(options_from);
  LearnerNodeOptions o;
  pnh.param("config", o.config, o.config);
  pnh.param("dataset", o.dataset, o.dataset);
  pnh.param("labels", o.labels, o.labels);
  pnh.param("labelled_fraction", o.labelled_fraction, o.labelled_fraction);
  pnh.param("split_seed", o.split_seed, o.split_seed);
  pnh.param("held_out_tasks", o.held_out_tasks, o.held_out_tasks);
  pnh.param("run_dir", o.run_dir, o.run_dir);
  pnh.param("rounds", o.rounds, o.rounds);
  pnh.param("k", o.k, o.k);
  pnh.param("steps", o.steps, o.steps);
  pnh.param("seed", o.seed, o.seed);
  pnh.param("env", o.env, o.env);
  pnh.param("threads", o.threads, o.threads);
  pnh.param("index", o.index, o.index);
  pnh.param("neighbours", o.neighbours, o.neighbours);
  pnh.param("selection", o.selection, o.selection);
  pnh.param("min_confidence", o.min_confidence, o.min_confidence);
  pnh.param("label_clusters", o.label_clusters, o.label_clusters);
  pnh.param("stop_on_validation_tr", o.stop_on_validation_tr, o.stop_on_validation_tr);
  pnh.param("warm_start", o.warm_start, o.warm_start);
  pnh.param("overrides", o.overrides, o.overrides);
  pnh.param("student_overrides", o.student_overrides, o.student_overrides);
  pnh.param("report", o.report, o.report);
  pnh.param("progress_period", o.progress_period, o.progress_period);
  pnh.param("exit_when_done", o.exit_when_done, o.exit_when_done);
  pnh.param("workers", o.distributed.workers, o.distributed.workers);
  pnh.param("store", o.distributed.store, o.distributed.store);
  pnh.param("store_timeout", o.distributed.timeout_s, o.distributed.timeout_s);
  own.param("rank", o.distributed.rank, o.distributed.rank);
  o.validate();
  return o;
}

}  // namespace ssosil_learning
