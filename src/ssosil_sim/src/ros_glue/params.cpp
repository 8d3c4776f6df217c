#include "ros_glue/params.h"

#include "ssosil_sim/errors.h"

namespace ssosil_sim {
namespace {

// Like NodeHandle::param, but a value of the wrong type is an error instead of the default.
template <class T>
void strictParam(const ros::NodeHandle& pnh, const std::string& name, T& value,
                 const char* type_name) {
  if (!pnh.hasParam(name)) return;
  if (!pnh.getParam(name, value))
    throw ConfigError("~" + name + " must be " + type_name + " (check the launch file or _" + name +
                      ":=...)");
}

}  // namespace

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
  if (source.empty()) throw ConfigError("~source must not be empty");
}

void CollectorOptions::validate() const {
  if (episodes_per_task < 1)
    throw ConfigError("~episodes_per_task must be >= 1, got " + std::to_string(episodes_per_task));
  if (tasks.empty()) throw ConfigError("~tasks must be 'all' or a comma list of task ids");
  if (seed < 0) throw ConfigError("~seed must be >= 0");
  if (!(episode_timeout > 0.0)) throw ConfigError("~episode_timeout must be > 0");
  if (max_attempts < 1)
    throw ConfigError("~max_attempts must be >= 1, got " + std::to_string(max_attempts));
  if (workers < 1) throw ConfigError("~workers must be >= 1, got " + std::to_string(workers));
  if (worker < 0 || worker >= workers)
    throw ConfigError("~worker must be in [0, " + std::to_string(workers - 1) + "], got " +
                      std::to_string(worker));
  if (barrier.empty()) throw ConfigError("~barrier must name a topic");
}

void TeleopOptions::validate() const {
  if (env != "pointmass" && env != "pinpad" && env != "scene")
    throw ConfigError("~env must be pointmass, pinpad or scene, got '" + env + "'");
  if (env == "scene" && scene.empty()) throw ConfigError("~env scene needs ~scene (its task file)");
  if (sim_ns.empty()) throw ConfigError("~sim_ns must not be empty");
  if (key_source != "tty" && key_source != "stdin" && key_source != "topic")
    throw ConfigError("~key_source must be tty, stdin or topic, got '" + key_source + "'");
  if (task < 0) throw ConfigError("~task must be a task id (>= 0), got " + std::to_string(task));
  if (seed < 0) throw ConfigError("~seed must be >= 0, got " + std::to_string(seed));
  if (!(rate > 0.0)) throw ConfigError("~rate must be > 0 Hz");
  if (!(hold_seconds > 0.0)) throw ConfigError("~hold_seconds must be > 0");
  if (!(force > 0.0 && force <= 1.0))
    throw ConfigError("~force must be in (0, 1], got " + std::to_string(force));
}

void StateMarkersOptions::validate() const {
  if (sim_ns.empty()) throw ConfigError("~sim_ns must not be empty");
  if (policy_status_topic.empty()) throw ConfigError("~policy_status_topic must not be empty");
  if (frame_id.empty()) throw ConfigError("~frame_id must not be empty");
}

EnvConfig loadEnvConfig(const ros::NodeHandle& pnh) {
  EnvConfig c;
  pnh.param("env", c.env, c.env);
  pnh.param("scene", c.scene, c.scene);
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
  pnh.param("source", o.source, o.source);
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
  strictParam(pnh, "max_attempts", o.max_attempts, "an integer");
  strictParam(pnh, "stay_up", o.stay_up, "true or false");
  pnh.param("wait_for_recorder", o.wait_for_recorder, o.wait_for_recorder);
  strictParam(pnh, "worker", o.worker, "an integer");
  strictParam(pnh, "workers", o.workers, "an integer");
  strictParam(pnh, "barrier", o.barrier, "a topic name");
  o.validate();
  return o;
}

TeleopOptions loadTeleopOptions(const ros::NodeHandle& pnh) {
  TeleopOptions o;
  strictParam(pnh, "env", o.env, "a string");
  strictParam(pnh, "scene", o.scene, "a string");
  strictParam(pnh, "sim_ns", o.sim_ns, "a string");
  strictParam(pnh, "key_source", o.key_source, "a string");
  strictParam(pnh, "task", o.task, "an integer");
  strictParam(pnh, "seed", o.seed, "an integer");
  strictParam(pnh, "rate", o.rate, "a number");
  strictParam(pnh, "hold_seconds", o.hold_seconds, "a number");
  strictParam(pnh, "force", o.force, "a number");
  strictParam(pnh, "wait_for_recorder", o.wait_for_recorder, "true or false");
  o.validate();
  return o;
}

StateMarkersOptions loadStateMarkersOptions(const ros::NodeHandle& pnh) {
  StateMarkersOptions o;
  pnh.param("sim_ns", o.sim_ns, o.sim_ns);
  pnh.param("policy_status_topic", o.policy_status_topic, o.policy_status_topic);
  pnh.param("frame_id", o.frame_id, o.frame_id);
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
