#pragma once

// The robot file: how a robot's own topics relate to the model's actions. One file says
// both how a recorded command (geometry_msgs/Twist, std_msgs/Float64MultiArray) becomes a
// training action and how the policy's action becomes a command for acting, so the two can
// never disagree. ROS-free: commands are plain vectors of slot values here; the message
// types are read and written by the bag reader and the policy node.
//
//   image_topic: /camera/image_raw      # the camera (sensor_msgs/Image or .../compressed)
//   command:
//     type: geometry_msgs/Twist         # or geometry_msgs/TwistStamped,
//                                       #    std_msgs/Float64MultiArray (then `size: N`)
//     topic: /cmd_vel
//     dimensions:                       # continuous actions: one per action dimension
//       - {field: linear.x, scale: 0.5, limit: 0.4}   # command = scale * action, |.| <= limit
//       - {field: linear.y, scale: 0.5}               # limit: scale (the action's [-1, 1])
//     # Float64MultiArray: {index: 0, scale: 1.0} instead of field.
//     # Discrete actions instead of dimensions: one command per action index,
//     # moves: [{}, {linear.y: 0.5}, {linear.y: -0.5}, ...]  (Float64MultiArray: lists)

#include <optional>
#include <string>
#include <vector>

namespace ssosil_learning {

enum class CommandType { Twist, TwistStamped, Float64MultiArray };

struct CommandDimension {
  int slot = 0;        // Twist: 0-5 = linear.x, .y, .z, angular.x, .y, .z; arrays: index
  double scale = 1.0;  // command value of action +1
  double limit = 1.0;  // |command| never exceeds it
};

class CommandMapping {
 public:
  // The six Twist fields in slot order.
  static const std::vector<std::string>& twistFields();

  CommandType type = CommandType::Twist;
  std::string type_name = "geometry_msgs/Twist";
  std::string topic;
  int slots = 6;                             // values per command (Twist: 6; arrays: size)
  std::vector<CommandDimension> dimensions;  // continuous
  std::vector<std::vector<double>> moves;    // discrete: slot values per action index

  bool discrete() const { return !moves.empty(); }
  // Values per action the model must produce (discrete: 1, the index).
  int actionDim() const { return discrete() ? 1 : static_cast<int>(dimensions.size()); }
  std::string slotName(int slot) const;  // "linear.x", "data[3]"

  // The command for one action (continuous: actionDim() values; discrete: the index as a
  // float): none for a NaN/inf value or an index without a move, which must not be sent.
  std::optional<std::vector<double>> toCommand(const float* action) const;
  std::vector<double> zeroCommand() const { return std::vector<double>(slots, 0.0); }

  // The action a recorded command stands for; none (with the reason in `error`) for a
  // NaN/inf value, a value beyond its dimension's scale (an action outside [-1, 1]: raise
  // the scale) or, discrete, a command that is none of the moves.
  std::optional<std::vector<float>> toAction(const std::vector<double>& command,
                                             std::string* error) const;

  // Throws ConfigError unless the model acts in this action space (what `where` names,
  // e.g. the checkpoint).
  void checkModel(int action_dim, bool discrete_actions, int action_classes,
                  const std::string& where) const;
};

struct RobotConfig {
  std::string file;  // where it was read from (named in errors)
  std::string image_topic;
  CommandMapping command;
};

// Reads and validates a robot file. Throws ConfigError naming the file and the key: an
// unknown key or command type, a Twist field that does not exist, an index outside the
// array, a slot used twice, a scale <= 0, a limit outside (0, scale], moves of the wrong
// size or both dimensions and moves.
RobotConfig loadRobotConfig(const std::string& path);
RobotConfig robotConfigFromYaml(const std::string& yaml_text, const std::string& file = "");

}  // namespace ssosil_learning
