#include "ssosil_learning/data/robot_config.h"

#include "ssosil_learning/data/demo_dataset.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw ConfigError((file_.empty() ? std::string("robot file") : file_) + ": " + key + ": " +
                      why);
  }

  void checkKeys(const YAML::Node& node, const std::string& where,
                 const std::set<std::string>& known) const {
    if (!node.IsMap()) fail(where.empty() ? "(top level)" : where, "expected a mapping");
    for (const auto& kv : node) {
      const std::string key = keyOf(kv.first, where);
      if (!known.count(key)) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(where.empty() ? key : where + "." + key, "unknown key (known: " + list + ")");
      }
    }
  }

  // A mapping's key as text; YAML also allows lists and mappings as keys.
  std::string keyOf(const YAML::Node& key, const std::string& where) const {
    if (!key.IsScalar()) fail(where.empty() ? "(top level)" : where, "a key that is not a name");
    return key.Scalar();
  }

  template <typename T>
  T get(const YAML::Node& node, const std::string& key, const std::string& where) const {
    try {
      return node[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(where + "." + key, "not a " + typeName<T>());
    }
  }

 private:
  template <typename T>
  static std::string typeName() {
    if (std::is_same<T, std::string>::value) return "string";
    if (std::is_integral<T>::value) return "integer";
    return "number";
  }

  std::string file_;
};

int twistSlot(const std::string& field) {
  const auto& fields = CommandMapping::twistFields();
  const auto it = std::find(fields.begin(), fields.end(), field);
  return it == fields.end() ? -1 : static_cast<int>(it - fields.begin());
}

std::string twistFieldList() {
  std::string out;
  for (const std::string& f : CommandMapping::twistFields()) out += (out.empty() ? "" : ", ") + f;
  return out;
}

}  // namespace

const std::vector<std::string>& CommandMapping::twistFields() {
  static const std::vector<std::string> fields = {"linear.x",  "linear.y",  "linear.z",
                                                  "angular.x", "angular.y", "angular.z"};
  return fields;
}

std::string CommandMapping::slotName(int slot) const {
  if (type == CommandType::Float64MultiArray) return "data[" + std::to_string(slot) + "]";
  return slot >= 0 && slot < 6 ? twistFields()[slot] : "slot " + std::to_string(slot);
}

std::optional<std::vector<double>> CommandMapping::toCommand(const float* action) const {
  std::vector<double> command = zeroCommand();
  if (discrete()) {
    const float index = action[0];
    if (!std::isfinite(index) || index < 0 || index >= static_cast<float>(moves.size()) ||
        index != std::floor(index))
      return std::nullopt;
    return moves[static_cast<std::size_t>(index)];
  }
  for (std::size_t i = 0; i < dimensions.size(); ++i) {
    if (!std::isfinite(action[i])) return std::nullopt;
    const CommandDimension& d = dimensions[i];
    command[d.slot] = std::clamp(d.scale * static_cast<double>(action[i]), -d.limit, d.limit);
  }
  return command;
}

std::optional<std::vector<float>> CommandMapping::toAction(const std::vector<double>& command,
                                                           std::string* error) const {
  if (static_cast<int>(command.size()) != slots) {
    *error = "a command of " + std::to_string(command.size()) + " values, the robot file says " +
             std::to_string(slots);
    return std::nullopt;
  }
  for (int s = 0; s < slots; ++s)
    if (!std::isfinite(command[s])) {
      *error = slotName(s) + " is " + std::to_string(command[s]);
      return std::nullopt;
    }
  if (discrete()) {
    for (std::size_t m = 0; m < moves.size(); ++m) {
      bool same = true;
      for (int s = 0; s < slots && same; ++s)
        same = std::abs(command[s] - moves[m][s]) <= 1e-6 * std::max(1.0, std::abs(moves[m][s]));
      if (same) return std::vector<float>{static_cast<float>(m)};
    }
    std::ostringstream text;
    text << "the command (";
    for (int s = 0; s < slots; ++s) text << (s ? ", " : "") << slotName(s) << " " << command[s];
    text << ") is none of the robot file's " << moves.size() << " moves";
    *error = text.str();
    return std::nullopt;
  }
  std::vector<float> action(dimensions.size());
  for (std::size_t i = 0; i < dimensions.size(); ++i) {
    const CommandDimension& d = dimensions[i];
    const double a = command[d.slot] / d.scale;
    // A little slack: scale * 1 written as float64 and read back divides to 1 + epsilon.
    if (std::abs(a) > 1.0 + 1e-6) {
      *error = slotName(d.slot) + " " + std::to_string(command[d.slot]) + " is beyond its scale " +
               std::to_string(d.scale) + " (an action outside [-1, 1]; raise the scale)";
      return std::nullopt;
    }
    action[i] = static_cast<float>(std::clamp(a, -1.0, 1.0));
  }
  return action;
}

void CommandMapping::checkModel(int action_dim, bool discrete_actions, int action_classes,
                                const std::string& where) const {
  if (discrete_actions != discrete())
    throw ConfigError("the robot file maps " +
                      std::string(discrete() ? "discrete moves" : "continuous dimensions") + ", " +
                      where + " acts with " + (discrete_actions ? "discrete" : "continuous") +
                      " actions");
  if (discrete_actions && static_cast<int>(moves.size()) != action_classes)
    throw ConfigError("the robot file has " + std::to_string(moves.size()) + " moves, " + where +
                      " has " + std::to_string(action_classes) + " discrete actions");
  if (!discrete_actions && action_dim != actionDim())
    throw ConfigError("the robot file maps " + std::to_string(actionDim()) +
                      " action dimension(s), " + where + " has " + std::to_string(action_dim));
}

RobotConfig robotConfigFromYaml(const std::string& yaml_text, const std::string& file) {
  const Reader r(file);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    r.fail("(parse)", e.what());
  }
  r.checkKeys(root, "", {"image_topic", "command"});
  RobotConfig config;
  config.file = file;
  if (root["image_topic"]) config.image_topic = r.get<std::string>(root, "image_topic", "");
  const YAML::Node c = root["command"];
  if (!c) r.fail("command", "missing");
  r.checkKeys(c, "command", {"type", "topic", "size", "dimensions", "moves"});
  CommandMapping& m = config.command;
  if (!c["type"]) r.fail("command.type", "missing");
  m.type_name = r.get<std::string>(c, "type", "command");
  if (m.type_name == "geometry_msgs/Twist") {
    m.type = CommandType::Twist;
  } else if (m.type_name == "geometry_msgs/TwistStamped") {
    m.type = CommandType::TwistStamped;
  } else if (m.type_name == "std_msgs/Float64MultiArray") {
    m.type = CommandType::Float64MultiArray;
  } else {
    r.fail("command.type", "'" + m.type_name +
                               "' is not geometry_msgs/Twist, geometry_msgs/TwistStamped or "
                               "std_msgs/Float64MultiArray");
  }
  if (!c["topic"]) r.fail("command.topic", "missing");
  m.topic = r.get<std::string>(c, "topic", "command");
  if (m.topic.empty()) r.fail("command.topic", "empty");
  const bool array = m.type == CommandType::Float64MultiArray;
  if (array) {
    if (!c["size"]) r.fail("command.size", "missing (values per std_msgs/Float64MultiArray)");
    m.slots = r.get<int>(c, "size", "command");
    if (m.slots < 1) r.fail("command.size", "must be >= 1");
  } else if (c["size"]) {
    r.fail("command.size", "only for std_msgs/Float64MultiArray");
  }

  if (c["dimensions"] && c["moves"]) r.fail("command", "either dimensions or moves, not both");
  if (!c["dimensions"] && !c["moves"])
    r.fail("command", "dimensions (continuous actions) or moves (discrete) missing");
  std::set<int> used;
  if (const YAML::Node dims = c["dimensions"]) {
    if (!dims.IsSequence() || dims.size() == 0) r.fail("command.dimensions", "a non-empty list");
    for (std::size_t i = 0; i < dims.size(); ++i) {
      const std::string where = "command.dimensions[" + std::to_string(i) + "]";
      r.checkKeys(dims[i], where, {array ? "index" : "field", "scale", "limit"});
      CommandDimension d;
      if (array) {
        if (!dims[i]["index"]) r.fail(where + ".index", "missing");
        d.slot = r.get<int>(dims[i], "index", where);
        if (d.slot < 0 || d.slot >= m.slots)
          r.fail(where + ".index", std::to_string(d.slot) + " is outside the array's size " +
                                       std::to_string(m.slots));
      } else {
        if (!dims[i]["field"]) r.fail(where + ".field", "missing");
        const std::string field = r.get<std::string>(dims[i], "field", where);
        d.slot = twistSlot(field);
        if (d.slot < 0)
          r.fail(where + ".field", "'" + field + "' is no Twist field (" + twistFieldList() + ")");
      }
      if (!used.insert(d.slot).second) r.fail(where, m.slotName(d.slot) + " is mapped twice");
      if (dims[i]["scale"]) d.scale = r.get<double>(dims[i], "scale", where);
      if (!(d.scale > 0) || !std::isfinite(d.scale)) r.fail(where + ".scale", "must be > 0");
      d.limit = dims[i]["limit"] ? r.get<double>(dims[i], "limit", where) : d.scale;
      if (!(d.limit > 0) || d.limit > d.scale) r.fail(where + ".limit", "must be in (0, scale]");
      m.dimensions.push_back(d);
    }
  }
  if (const YAML::Node moves = c["moves"]) {
    if (!moves.IsSequence() || moves.size() < 2) r.fail("command.moves", "a list of >= 2 moves");
    for (std::size_t i = 0; i < moves.size(); ++i) {
      const std::string where = "command.moves[" + std::to_string(i) + "]";
      std::vector<double> values(m.slots, 0.0);
      if (array) {
        if (!moves[i].IsSequence() || static_cast<int>(moves[i].size()) != m.slots)
          r.fail(where, "a list of " + std::to_string(m.slots) + " values");
        for (int s = 0; s < m.slots; ++s) {
          try {
            values[s] = moves[i][s].as<double>();
          } catch (const YAML::Exception&) {
            r.fail(where, "not a list of numbers");
          }
        }
      } else {
        if (!moves[i].IsMap()) r.fail(where, "a mapping of Twist fields to values");
        for (const auto& kv : moves[i]) {
          const std::string field = r.keyOf(kv.first, where);
          const int slot = twistSlot(field);
          if (slot < 0) r.fail(where + "." + field, "no Twist field (" + twistFieldList() + ")");
          values[slot] = r.get<double>(moves[i], field, where);
        }
      }
      for (double v : values)
        if (!std::isfinite(v)) r.fail(where, "NaN or inf");
      for (std::size_t j = 0; j < m.moves.size(); ++j)
        if (m.moves[j] == values)
          r.fail(where, "the same command as moves[" + std::to_string(j) + "]");
      m.moves.push_back(values);
    }
  }
  return config;
}

DatasetLoadOptions robotLoadOptions(const std::string& robot_file) {
  DatasetLoadOptions options;
  if (robot_file.empty()) return options;
  const RobotConfig robot = loadRobotConfig(robot_file);
  options.topics.image = robot.image_topic;
  options.topics.action = robot.command.topic;
  options.topics.command = robot.command;
  return options;
}

RobotConfig loadRobotConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot read the robot file");
  std::ostringstream text;
  text << in.rdbuf();
  return robotConfigFromYaml(text.str(), path);
}

}  // namespace ssosil_learning
