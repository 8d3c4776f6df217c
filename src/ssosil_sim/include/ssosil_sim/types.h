#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ssosil_sim {

enum class ActionType { Continuous, Discrete };

// An action as the environments take it; which field counts depends on `type`.
struct Action {
  ActionType type = ActionType::Continuous;
  std::vector<float> continuous;  // pointmass: [fx, fy] in [-1, 1]
  int discrete = 0;  // pinpad: a pin_pad::Move (0 no-op, 1 up, 2 down, 3 left, 4 right)

  static Action makeContinuous(float fx, float fy) {
    Action a;
    a.type = ActionType::Continuous;
    a.continuous = {fx, fy};
    return a;
  }
  static Action makeDiscrete(int index) {
    Action a;
    a.type = ActionType::Discrete;
    a.discrete = index;
    return a;
  }
};

// What step() did with an action.
enum class ActionCheck {
  Applied,   // valid, applied as given
  Clamped,   // out of range, applied after clamping to [-1, 1]
  Rejected,  // wrong type or dimension, NaN/inf, bad index, or episode already done
};

// An RGB image, row-major, top row first, 3 bytes per pixel (ROS "rgb8").
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// Privileged state (experts, tf, tests). Units and frames as in ssosil_msgs/SimState.
struct EnvState {
  int task_id = -1;
  std::uint32_t seed = 0;
  int step = 0;
  Vec2 agent_position;
  Vec2 agent_velocity;
  std::vector<Vec2> object_positions;  // pointmass: [target, distractor]; pinpad: 6 pads;
                                       // scene: the objects, in the file's body order
  std::vector<int> object_ids;         // pointmass: object ids; pinpad: colour of each pad;
                                       // scene: the kind each object shows
  std::vector<int> pads_pressed;       // pinpad only
  // Scene envs: the goal the task is at (world frame, m), how many of the task's goals were
  // reached, and the joint state (the model's qpos and qvel) an expert reads the arm from.
  Vec3 goal_position;
  int goals_reached = 0;
  std::vector<double> joint_positions;
  std::vector<double> joint_velocities;
  bool done = false;
  bool success = false;
};

}  // namespace ssosil_sim
