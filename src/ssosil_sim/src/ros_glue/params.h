#pragma once

#include <string>

#include <ros/node_handle.h>

#include "ssosil_sim/dart_noise.h"
#include "ssosil_sim/env_config.h"

namespace ssosil_sim {

// Options of sim_node beyond the environment itself.
struct SimNodeOptions {
  std::string mode = "lockstep";  // "lockstep": step when the action for the current
                                  // observation arrives; "free_running": step at `rate`
  double rate = 10.0;             // Hz, free-running mode
  int initial_task = -1;          // reset into this task at start-up; -1 = wait for reset
  int initial_seed = 0;
  std::string world_frame = "world";
  std::string agent_frame = "agent";
  std::string camera_frame = "camera";

  void validate() const;  // throws ConfigError naming the parameter
};

// Options of recorder_node.
struct RecorderOptions {
  std::string out_dir;              // required: where bags and index.csv go
  std::string compression = "lz4";  // "lz4", "bz2" or "none"
  double finalize_timeout = 5.0;    // s (wall) to wait for an episode's last messages

  void validate() const;
};

// Options of collector_node: which episodes to run.
struct CollectorOptions {
  int episodes_per_task = 1;
  std::string tasks = "all";      // "all" or a comma list of task ids
  int seed = 0;                   // episode seeds are seed, seed + 1, ...
  double episode_timeout = 30.0;  // s (wall) per episode before giving up
  bool wait_for_recorder = true;  // false: only run the episodes (benchmarks), no bags

  void validate() const;
};

// Read from the private node handle, falling back to the struct defaults; validated.
EnvConfig loadEnvConfig(const ros::NodeHandle& pnh);
SimNodeOptions loadSimNodeOptions(const ros::NodeHandle& pnh);
RecorderOptions loadRecorderOptions(const ros::NodeHandle& pnh);
CollectorOptions loadCollectorOptions(const ros::NodeHandle& pnh);

// expert_node's ~dart_noise (default 0, off); throws ConfigError outside [0, 1].
DartNoise loadDartNoise(const ros::NodeHandle& pnh);

}  // namespace ssosil_sim
