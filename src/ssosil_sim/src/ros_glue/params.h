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
  std::string source = "expert";    // who acted, written into every episode info

  void validate() const;
};

// Options of collector_node: which episodes to run.
struct CollectorOptions {
  int episodes_per_task = 1;
  std::string tasks = "all";      // "all" or a comma list of task ids
  int seed = 0;                   // episode seeds are seed, seed + 1, ...
  double episode_timeout = 30.0;  // s (wall) per attempt at an episode
  int max_attempts = 3;           // attempts at an episode the recorder did not write
  // After its episodes, stay up until shutdown, so that the latched `collection_summary`
  // stays readable (a launch that does not end with the collection).
  bool stay_up = false;
  bool wait_for_recorder = true;  // false: only run the episodes (benchmarks), no bags
  // Parallel collection: this collector runs the episodes whose index (in task-major order,
  // the serial collector's) is `worker` modulo `workers`, with the serial run's seeds; when
  // done it announces `worker` on `barrier` (latched) and ends once all workers have.
  int worker = 0;
  int workers = 1;
  std::string barrier = "collection_done";

  void validate() const;
};

// Options of teleop_node.
struct TeleopOptions {
  std::string env = "pointmass";   // pointmass, pinpad or scene; must be what the sim runs
  std::string scene;               // env scene: the task file (its name, keys and moves)
  std::string sim_ns = "sim";      // namespace of the sim's topics and services
  std::string key_source = "tty";  // "tty", "stdin" or "topic" (teleop/keys, std_msgs/String)
  int task = 0;                    // task of every episode
  int seed = 0;                    // seed of the first episode; then seed + 1, ...
  double rate = 10.0;              // Hz: pointmass actions per second
  double hold_seconds = 0.25;      // pointmass: a key counts as held this long after a press
  double force = 1.0;              // pointmass: force magnitude per axis, in (0, 1]
  bool wait_for_recorder = false;  // wait for <sim_ns>/recorder_ready before the first reset

  void validate() const;
};

// Options of state_markers_node.
struct StateMarkersOptions {
  std::string sim_ns = "sim";
  std::string policy_status_topic = "/policy/status";
  std::string frame_id = "world";  // used until a state names its frame

  void validate() const;
};

// Read from the private node handle, falling back to the struct defaults; validated.
EnvConfig loadEnvConfig(const ros::NodeHandle& pnh);
SimNodeOptions loadSimNodeOptions(const ros::NodeHandle& pnh);
RecorderOptions loadRecorderOptions(const ros::NodeHandle& pnh);
CollectorOptions loadCollectorOptions(const ros::NodeHandle& pnh);
TeleopOptions loadTeleopOptions(const ros::NodeHandle& pnh);
StateMarkersOptions loadStateMarkersOptions(const ros::NodeHandle& pnh);

// expert_node's ~dart_noise (default 0, off); throws ConfigError outside [0, 1].
DartNoise loadDartNoise(const ros::NodeHandle& pnh);

}  // namespace ssosil_sim
