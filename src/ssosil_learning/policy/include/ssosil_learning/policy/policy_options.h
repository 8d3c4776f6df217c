#pragma once

#include <string>
#include <vector>

namespace ssosil_learning {

// Parameters of policy_node (private namespace); defaults live here.
struct PolicyNodeOptions {
  std::string checkpoint;  // checkpoint or run dir; empty: start without a model and wait
                           // for policy/load_checkpoint
  // Demo bags to condition on at start (~demo: one path, or several of one task comma
  // separated: the policy takes the normalised mean of their embeddings); empty: none yet.
  std::vector<std::string> demos;
  // Image topic of demo bags not written by our recorder (path and set_demo); empty: the
  // bag's only sensor_msgs/Image or CompressedImage topic.
  std::string demo_image_topic;
  // Relative paths (checkpoint, demo, and those in service requests) are taken relative to
  // this directory; the launch files pass the directory roslaunch was started in (nodes
  // run in ROS_HOME). Empty: the node's working directory.
  std::string base_dir;
  std::string demo_topic_prefix = "/demo";  // gathers <prefix>/image + <prefix>/episode_info
  std::string sim_ns = "sim";               // the sim's topics and reset service
  std::string env;                 // expected env of checkpoint and sim; empty: the checkpoint's
  int threads = 1;                 // torch intra-op threads
  std::string precision = "fp32";  // fp32, bf16 or auto (PolicyRunnerConfig)
  int image_width = 0;             // observation size; 0: any square size
  int image_height = 0;
  double stuck_timeout = 5.0;  // s (wall) without a new observation after an action
  // s (wall) without played frames that ends a demo without episode info (any image bag);
  // frames after such a pause start a new demo.
  double demo_gap = 2.0;
  double demo_timeout = 1.0;   // s (wall) to wait for missing frames after the episode info
  double status_period = 1.0;  // s between heartbeat status messages
  // Episodes this node starts itself (policy.launch): resets the sim with `task` (-1: the
  // demo's task) and `seed` (-1: a fresh seed from the clock; then seed + 1, ...), prints
  // each result. 0: only answer observations (evaluation, interactive use).
  int episodes = 0;
  int task = -1;
  long seed = -1;
  bool exit_when_done = false;  // shut down after `episodes` episodes

  // Camera mode (a robot, no sim): between policy/start and policy/stop the policy acts on
  // the frames of `camera_topic` (empty: the robot file's image_topic) and publishes the
  // robot file's commands (no robot file: ssosil_msgs/Action on `action_topic`).
  std::string robot;  // robot file
  std::string camera_topic;
  std::string image_transport = "raw";  // or "compressed" (<camera_topic>/compressed)
  std::string action_topic = "sim/action";
  double rate = 0.0;           // Hz: act at most this often; 0: on every frame
  double frame_timeout = 0.5;  // s (wall) without a frame while driving: zero command
  bool cameraMode() const { return !robot.empty() || !camera_topic.empty(); }

  void validate() const;  // throws ConfigError naming the parameter
};

// `path` as is when empty or absolute, else `base_dir`/`path` (base_dir empty: as is).
std::string resolvePath(const std::string& base_dir, const std::string& path);

}  // namespace ssosil_learning
