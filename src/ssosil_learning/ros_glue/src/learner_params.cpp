#include "ssosil_learning/ros_glue/learner_params.h"

#include <string>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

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
  pnh.param("steps", o.steps, o.steps);
  pnh.param("seed", o.seed, o.seed);
  pnh.param("env", o.env, o.env);
  pnh.param("threads", o.threads, o.threads);
  if (o.steps > 0) o.pipeline.teacher_steps = o.pipeline.student_steps = o.steps;
  // Unset: the pipeline's default (~teacher_steps, ~student_steps: ~steps); set to a value of
  // another type: refused, not ignored.
  visitPipelineSettings(o.pipeline, [&](const char* key, auto& field, const char*) {
    if (pnh.hasParam(key) && !pnh.getParam(key, field))
      throw ConfigError("~" + std::string(key) + " has a value of the wrong type");
  });
  o.pipeline.dir = o.run_dir;
  pnh.param("overrides", o.overrides, o.overrides);
  pnh.param("student_overrides", o.pipeline.student_overrides, o.pipeline.student_overrides);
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
