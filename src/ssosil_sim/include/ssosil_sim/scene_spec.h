#pragma once

#include <array>
#include <string>
#include <vector>

namespace ssosil_sim {

// A closed interval [lo, hi] a reset draws uniformly from.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

// One goal of a task: the object that shows a kind (colour and/or shape), or a fixed body or
// site of the model.
struct SceneGoal {
  enum class Type { Object, Body, Site };
  Type type = Type::Object;
  int kind = -1;     // Object: index into SceneSpec::kindName()
  std::string name;  // Body / Site: the model's name for it
};

struct SceneTask {
  std::string name;              // e.g. "reach_red_box"; unique in the file
  std::vector<SceneGoal> goals;  // reached in this order; at least one
};

// The objects a reset places and dresses: bodies of the model, each holding one geom per
// shape (named <body><suffix>; the others are hidden) and coloured from the palette.
struct SceneObjects {
  std::vector<std::string> bodies;
  // Placement of each body's (x, y), z as the model has it: a box, or polar around the
  // world origin (radius, angle in radians).
  bool polar = false;
  Range x, y;
  Range radius, angle;
  double gap = 0.0;  // minimal distance between object centres (m)
  std::vector<std::string> shape_names;
  std::vector<std::string> shape_suffixes;  // one per shape
  std::vector<std::string> colour_names;
  std::vector<std::array<float, 4>> colours;  // rgba in [0, 1], one per colour
  // Other objects differ from the first goal's object in these ("colour", "shape"); they
  // always show other kinds.
  bool distractors_differ_in_colour = false;
  bool distractors_differ_in_shape = false;
};

// A scene environment as its task file describes it (YAML; see the package's scenes/).
struct SceneSpec {
  std::string path;        // the task file
  std::string name;        // the environment's name: bags, checkpoints and policies carry it
  std::string model_path;  // MJCF, resolved against the task file's folder
  std::string camera;
  int image_width = 64;
  int image_height = 64;

  // Continuous: action i in [-1, 1] is mapped onto actuator i's ctrlrange, or, with
  // effector_velocity_axes, is the effector site's velocity along world axis i (0 x, 1 y, 2 z)
  // in units of effector_velocity_max (m/s): the joints follow it kinematically through the
  // site's Jacobian, as a velocity-controlled arm does. Discrete: move k sets the action to
  // moves[k] (each in [-1, 1], mapped the same way).
  std::vector<std::string> actuators;
  std::vector<int> effector_velocity_axes;
  double effector_velocity_max = 0.0;
  std::vector<std::vector<double>> moves;
  std::vector<std::string> move_names;  // one per move, for teleop and messages

  // Teleop keys (up, down, left, right): continuous, the action a held key adds; discrete,
  // the move a press makes (and space's, index 4). Empty / -1: the key does nothing.
  std::array<std::vector<double>, 4> teleop_push;
  std::array<int, 5> teleop_moves = {-1, -1, -1, -1, -1};

  std::string effector;  // a site
  int step_limit = 50;
  int frame_skip = 1;
  double success_radius = 0.05;  // m, effector to goal
  int success_hold_steps = 10;
  std::array<bool, 3> success_axes = {true, true, true};  // which of x, y, z the distance uses

  std::vector<std::string> reset_joints;  // drawn uniformly from reset_ranges at every reset
  std::vector<Range> reset_ranges;
  double effector_gap = 0.0;  // minimal start distance of the effector to every object (m)

  SceneObjects objects;
  std::vector<SceneTask> tasks;

  // Generic expert: PD on the effector (its velocity, for effector_velocity actions; else
  // torques through the Jacobian onto the actuators).
  double expert_kp = 10.0;
  double expert_kd = 1.0;
  double expert_noise = 0.0;     // Gaussian stddev on each action dimension
  double expert_damping = 1e-4;  // regularises J J^T near singular poses (m^2)

  bool discrete() const { return !moves.empty(); }
  bool effectorVelocity() const { return !effector_velocity_axes.empty(); }
  // Values per action (or per move): one per actuator or velocity axis.
  int commandDim() const {
    return static_cast<int>(effectorVelocity() ? effector_velocity_axes.size() : actuators.size());
  }
  int numKinds() const;
  // "red box", "red", "box": the object kind k (shape-major: shape * colours + colour).
  std::string kindName(int kind) const;
  int kindColour(int kind) const;  // -1 where the palette has no colours
  int kindShape(int kind) const;   // -1 where the palette has no shapes
};

// Reads and checks a task file: every key known, every value in range, every task with a
// goal and a unique name. Names of the model (camera, site, bodies, actuators, joints) are
// checked when the model is loaded. Throws ConfigError naming the file and the item.
SceneSpec loadSceneSpec(const std::string& path);

}  // namespace ssosil_sim
