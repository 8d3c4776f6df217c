#include "ros_glue/params.h"

#include "ssosil_sim/errors.h"

namespace ssosil_sim {

void SimNodeOptions::validate() const {
  if (mode != "lockstep" && mode != "free_running")
    throw ConfigError("~mode must be 'lockstep' or 'free_running', got '" + mode + "'");
  if (!(rate > 0.0)) throw ConfigError("~rate must be > 0 Hz");
  if (initial_task < -1) throw ConfigError("~initial_task must be -1 (none) or a task id");
  if (world_frame.empty() || agent_frame.empty() || world_frame == agent_frame)
    throw ConfigError("~world_frame and ~agent_frame must be non-empty and different");
}

void RecorderOptions::validate() const {
  if (out_dir.empty()) throw ConfigError("~out_dir is required");
  if (compression != "lz4" && compression != "bz2" && compression != "none")
    throw ConfigError("~compression must be lz4, bz2 or none, got '" + compression + "'");
  if (!(finalize_timeout > 0.0)) throw ConfigError("~finalize_timeout must be > 0");
}

void CollectorOptions::validate() const {
  if (episodes_per_task < 1)
    throw ConfigError("~episodes_per_task must be >= 1, got " + std::to_string(episodes_per_task));
  if (tasks.empty()) throw ConfigError("~tasks must be 'all' or a comma list of task ids");
  if (seed < 0) throw ConfigError("~seed must be >= 0");
  if (!(episode_timeout > 0.0)) throw ConfigError("~episode_timeout must be > 0");
}

EnvConfig loadEnvConfig(const ros::NodeHandle& pnh) {
  EnvConfig c;
  pnh.param("env", c.env, c.env);
  pnh.param("model_path", c.model_path, c.model_path);
  pnh.param("image_size", c.image_size, c.image_size);
  pnh.param("max_steps", c.max_steps, c.max_steps);
  pnh.param("success_hold_steps", c.success_hold_steps, c.success_hold_steps);
  pnh.param("end_on_success", c.end_on_success, c.end_on_success);
  pnh.param("frame_skip", c.frame_skip, c.frame_skip);
  pnh.param("shadows", c.shadows, c.shadows);
  pnh.param("render_backend", c.render_backend, c.render_backend);
  pnh.param("pinpad_max_steps", c.pinpad_max_steps, c.pinpad_max_steps);
  c.validate();
  return c;
}

SimNodeOptions loadSimNodeOptions(const ros::NodeHandle& pnh) {
  SimNodeOptions o;
  pnh.param("mode", o.mode, o.mode);
  pnh.param("rate", o.rate, o.rate);
  pnh.param("initial_task", o.initial_task, o.initial_task);
  pnh.param("initial_seed", o.initial_seed, o.initial_seed);
  pnh.param("world_frame", o.world_frame, o.world_frame);
  pnh.param("agent_frame", o.agent_frame, o.agent_frame);
  pnh.param("camera_frame", o.camera_frame, o.camera_frame);
  o.validate();
  return o;
}

RecorderOptions loadRecorderOptions(const ros::NodeHandle& pnh) {
  RecorderOptions o;
  pnh.param("out_dir", o.out_dir, o.out_dir);
  pnh.param("compression", o.compression, o.compression);
  pnh.param("finalize_timeout", o.finalize_timeout, o.finalize_timeout);
  o.validate();
  return o;
}

CollectorOptions loadCollectorOptions(const ros::NodeHandle& pnh) {
  CollectorOptions o;
  pnh.param("episodes_per_task", o.episodes_per_task, o.episodes_per_task);
  // `tasks` may arrive as an int from the launch file ("3"), so accept both.
  int single_task = -1;
  if (pnh.getParam("tasks", single_task)) {
    o.tasks = std::to_string(single_task);
  } else {
    pnh.param("tasks", o.tasks, o.tasks);
  }
  pnh.param("seed", o.seed, o.seed);
  pnh.param("episode_timeout", o.episode_timeout, o.episode_timeout);
  pnh.param("wait_for_recorder", o.wait_for_recorder, o.wait_for_recorder);
  o.validate();
  return o;
}

DartNoise loadDartNoise(const ros::NodeHandle& pnh) {
  double level = 0.0;
  pnh.param("dart_noise", level, level);
  try {
    return DartNoise(level);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("~") + e.what());
  }
}

}  // namespace ssosil_sim
