#include "ssosil_sim/scene_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {

int SceneSpec::numKinds() const {
  const int shapes = std::max<int>(1, objects.shape_names.size());
  const int colours = std::max<int>(1, objects.colour_names.size());
  return objects.bodies.empty() ? 0 : shapes * colours;
}

int SceneSpec::kindColour(int kind) const {
  if (objects.colour_names.empty()) return -1;
  return kind % static_cast<int>(objects.colour_names.size());
}

int SceneSpec::kindShape(int kind) const {
  if (objects.shape_names.empty()) return -1;
  return kind / std::max<int>(1, objects.colour_names.size());
}

std::string SceneSpec::kindName(int kind) const {
  if (kind < 0 || kind >= numKinds()) return "unknown";
  const int colour = kindColour(kind);
  const int shape = kindShape(kind);
  std::string out;
  if (colour >= 0) out = objects.colour_names[colour];
  if (shape >= 0) out += (out.empty() ? "" : " ") + objects.shape_names[shape];
  return out.empty() ? "object" : out;
}

namespace {

// Parses one task file; every error names the file and the item (a dotted key path).
class SpecReader {
 public:
  explicit SpecReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& item, const std::string& what) const {
    throw ConfigError(path_ + ": " + item + ": " + what);
  }

  YAML::Node load() const {
    try {
      return YAML::LoadFile(path_);
    } catch (const YAML::BadFile&) {
      throw ConfigError(path_ + ": cannot open scene file");
    } catch (const YAML::Exception& e) {
      throw ConfigError(path_ + ": not valid YAML: " + e.what());
    }
  }

  // A map whose keys are all in `known`.
  void requireMap(const YAML::Node& node, const std::string& item,
                  const std::set<std::string>& known) const {
    if (!node.IsMap()) fail(item, "must be a map");
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!known.count(key)) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(join(item, key), "unknown key (expected one of " + list + ")");
      }
    }
  }

  template <typename T>
  T scalar(const YAML::Node& node, const std::string& item) const {
    if (!node || !node.IsScalar()) fail(item, "missing or not a single value");
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(item, "'" + node.Scalar() + "' is not a " + typeName<T>());
    }
  }

  std::string name(const YAML::Node& node, const std::string& item) const {
    const std::string s = scalar<std::string>(node, item);
    if (s.empty()) fail(item, "must not be empty");
    return s;
  }

  double number(const YAML::Node& node, const std::string& item) const {
    const double v = scalar<double>(node, item);
    if (!std::isfinite(v)) fail(item, "must be finite");
    return v;
  }

  int integer(const YAML::Node& node, const std::string& item, int lo, int hi) const {
    const int v = scalar<int>(node, item);
    if (v < lo || v > hi)
      fail(item, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                     std::to_string(v));
    return v;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& item) const {
    if (!node || !node.IsSequence()) fail(item, "must be a list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i)
      out.push_back(number(node[i], item + "[" + std::to_string(i) + "]"));
    return out;
  }

  Range range(const YAML::Node& node, const std::string& item) const {
    const std::vector<double> v = numbers(node, item);
    if (v.size() != 2 || v[0] > v[1]) fail(item, "must be [lo, hi] with lo <= hi");
    return Range{v[0], v[1]};
  }

  std::vector<std::string> names(const YAML::Node& node, const std::string& item) const {
    if (!node || !node.IsSequence() || node.size() == 0) fail(item, "must be a non-empty list");
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(name(node[i], item + "[" + std::to_string(i) + "]"));
      if (!seen.insert(out.back()).second) fail(item, "'" + out.back() + "' is named twice");
    }
    return out;
  }

  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

  const std::string& path() const { return path_; }

 private:
  template <typename T>
  static const char* typeName() {
    if (std::is_same<T, int>::value) return "whole number";
    if (std::is_same<T, double>::value) return "number";
    if (std::is_same<T, bool>::value) return "boolean";
    return "string";
  }

  std::string path_;
};

std::string folderOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

void readCamera(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  r.requireMap(node, "camera", {"name", "width", "height"});
  s.camera = r.name(node["name"], "camera.name");
  s.image_width = r.integer(node["width"], "camera.width", 16, 512);
  s.image_height = r.integer(node["height"], "camera.height", 16, 512);
}

void readEffectorVelocity(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  r.requireMap(node, "action.effector_velocity", {"axes", "max"});
  const std::vector<std::string> axes = r.names(node["axes"], "action.effector_velocity.axes");
  for (const std::string& a : axes) {
    const int axis = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
    if (axis < 0) r.fail("action.effector_velocity.axes", "'" + a + "' is not x, y or z");
    if (std::find(s.effector_velocity_axes.begin(), s.effector_velocity_axes.end(), axis) !=
        s.effector_velocity_axes.end())
      r.fail("action.effector_velocity.axes", "'" + a + "' is named twice");
    s.effector_velocity_axes.push_back(axis);
  }
  s.effector_velocity_max = r.number(node["max"], "action.effector_velocity.max");
  if (s.effector_velocity_max <= 0.0) r.fail("action.effector_velocity.max", "must be > 0 (m/s)");
}

void readAction(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  r.requireMap(node, "action", {"actuators", "effector_velocity", "moves"});
  if (static_cast<bool>(node["actuators"]) == static_cast<bool>(node["effector_velocity"]))
    r.fail("action", "needs exactly one of actuators and effector_velocity");
  if (node["actuators"]) s.actuators = r.names(node["actuators"], "action.actuators");
  if (node["effector_velocity"]) readEffectorVelocity(r, node["effector_velocity"], s);
  const std::string unit = s.effectorVelocity() ? " velocity axes" : " actuators";
  if (!node["moves"]) return;
  const YAML::Node moves = node["moves"];
  if (!moves.IsSequence() || moves.size() < 2) r.fail("action.moves", "must list >= 2 moves");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const std::string item = "action.moves[" + std::to_string(i) + "]";
    r.requireMap(moves[i], item, {"name", "ctrl"});
    const std::string move_name = r.name(moves[i]["name"], item + ".name");
    if (!seen.insert(move_name).second) r.fail(item, "move '" + move_name + "' is named twice");
    const std::vector<double> ctrl = r.numbers(moves[i]["ctrl"], item + ".ctrl");
    if (static_cast<int>(ctrl.size()) != s.commandDim())
      r.fail(item + ".ctrl", "has " + std::to_string(ctrl.size()) + " values for " +
                                 std::to_string(s.commandDim()) + unit);
    for (double c : ctrl)
      if (c < -1.0 || c > 1.0) r.fail(item + ".ctrl", "values must be in [-1, 1]");
    s.move_names.push_back(move_name);
    s.moves.push_back(ctrl);
  }
}

void readSuccess(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  r.requireMap(node, "success", {"radius", "hold_steps", "axes"});
  s.success_radius = r.number(node["radius"], "success.radius");
  if (s.success_radius <= 0.0) r.fail("success.radius", "must be > 0");
  if (node["hold_steps"])
    s.success_hold_steps = r.integer(node["hold_steps"], "success.hold_steps", 1, s.step_limit);
  if (node["axes"]) {
    s.success_axes = {false, false, false};
    for (const std::string& axis : r.names(node["axes"], "success.axes")) {
      if (axis != "x" && axis != "y" && axis != "z")
        r.fail("success.axes", "'" + axis + "' is not x, y or z");
      s.success_axes[axis[0] - 'x'] = true;
    }
  }
}

void readReset(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  r.requireMap(node, "reset", {"joints", "effector_gap"});
  if (node["joints"]) {
    const YAML::Node joints = node["joints"];
    if (!joints.IsMap()) r.fail("reset.joints", "must map joint names to [lo, hi]");
    for (const auto& kv : joints) {
      const std::string joint = kv.first.as<std::string>();
      s.reset_joints.push_back(joint);
      s.reset_ranges.push_back(r.range(kv.second, "reset.joints." + joint));
    }
  }
  if (node["effector_gap"]) {
    s.effector_gap = r.number(node["effector_gap"], "reset.effector_gap");
    if (s.effector_gap < 0.0) r.fail("reset.effector_gap", "must be >= 0");
  }
}

void readObjects(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  SceneObjects& o = s.objects;
  r.requireMap(node, "objects",
               {"bodies", "position", "gap", "shapes", "colours", "distractors_differ_in"});
  o.bodies = r.names(node["bodies"], "objects.bodies");
  const YAML::Node pos = node["position"];
  if (!pos) r.fail("objects.position", "missing: a box {x, y} or polar {radius, angle}");
  r.requireMap(pos, "objects.position", {"x", "y", "radius", "angle"});
  o.polar = pos["radius"] || pos["angle"];
  if (o.polar) {
    if (pos["x"] || pos["y"]) r.fail("objects.position", "either {x, y} or {radius, angle}");
    o.radius = r.range(pos["radius"], "objects.position.radius");
    o.angle = r.range(pos["angle"], "objects.position.angle");
    if (o.radius.lo < 0.0) r.fail("objects.position.radius", "must be >= 0");
  } else {
    o.x = r.range(pos["x"], "objects.position.x");
    o.y = r.range(pos["y"], "objects.position.y");
  }
  if (node["gap"]) {
    o.gap = r.number(node["gap"], "objects.gap");
    if (o.gap < 0.0) r.fail("objects.gap", "must be >= 0");
  }
  if (node["shapes"]) {
    const YAML::Node shapes = node["shapes"];
    if (!shapes.IsMap() || shapes.size() == 0)
      r.fail("objects.shapes", "must map shape names to geom suffixes");
    for (const auto& kv : shapes) {
      o.shape_names.push_back(kv.first.as<std::string>());
      o.shape_suffixes.push_back(r.name(kv.second, "objects.shapes." + o.shape_names.back()));
    }
  }
  if (node["colours"]) {
    const YAML::Node colours = node["colours"];
    if (!colours.IsMap() || colours.size() == 0)
      r.fail("objects.colours", "must map colour names to [r, g, b, a]");
    for (const auto& kv : colours) {
      const std::string colour = kv.first.as<std::string>();
      const std::string item = "objects.colours." + colour;
      const std::vector<double> rgba = r.numbers(kv.second, item);
      if (rgba.size() != 4) r.fail(item, "must be [r, g, b, a]");
      std::array<float, 4> c{};
      for (int i = 0; i < 4; ++i) {
        if (rgba[i] < 0.0 || rgba[i] > 1.0) r.fail(item, "values must be in [0, 1]");
        c[i] = static_cast<float>(rgba[i]);
      }
      o.colour_names.push_back(colour);
      o.colours.push_back(c);
    }
  }
  if (node["distractors_differ_in"]) {
    const YAML::Node differ = node["distractors_differ_in"];
    if (!differ.IsSequence()) r.fail("objects.distractors_differ_in", "must be a list");
    for (std::size_t i = 0; i < differ.size(); ++i) {
      const std::string what =
          r.name(differ[i], "objects.distractors_differ_in[" + std::to_string(i) + "]");
      if (what == "colour" && !o.colour_names.empty()) {
        o.distractors_differ_in_colour = true;
      } else if (what == "shape" && !o.shape_names.empty()) {
        o.distractors_differ_in_shape = true;
      } else {
        r.fail("objects.distractors_differ_in",
               "'" + what + "' is not colour or shape, or the palette has none");
      }
    }
  }
}

SceneGoal readGoal(const SpecReader& r, const YAML::Node& node, const std::string& item,
                   const SceneSpec& s) {
  r.requireMap(node, item, {"object", "body", "site"});
  if (node.size() != 1) r.fail(item, "must be one of {object: KIND}, {body: NAME}, {site: NAME}");
  SceneGoal g;
  if (node["object"]) {
    const std::string kind = r.name(node["object"], item + ".object");
    g.type = SceneGoal::Type::Object;
    for (int k = 0; k < s.numKinds(); ++k)
      if (s.kindName(k) == kind) g.kind = k;
    if (g.kind < 0) {
      std::string known;
      for (int k = 0; k < s.numKinds() && k < 4; ++k)
        known += (k ? ", '" : "'") + s.kindName(k) + "'";
      r.fail(item + ".object", "no object kind '" + kind + "'" +
                                   (known.empty() ? " (the file has no objects)"
                                                  : " (kinds are named like " + known + ")"));
    }
  } else if (node["body"]) {
    g.type = SceneGoal::Type::Body;
    g.name = r.name(node["body"], item + ".body");
  } else {
    g.type = SceneGoal::Type::Site;
    g.name = r.name(node["site"], item + ".site");
  }
  return g;
}

void readTasks(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  if (!node || !node.IsSequence() || node.size() == 0) r.fail("tasks", "must list >= 1 task");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item = "tasks[" + std::to_string(i) + "]";
    r.requireMap(node[i], item, {"name", "goal"});
    SceneTask task;
    task.name = r.name(node[i]["name"], item + ".name");
    if (!seen.insert(task.name).second) r.fail(item, "task '" + task.name + "' is named twice");
    const YAML::Node goal = node[i]["goal"];
    if (!goal || !goal.IsSequence() || goal.size() == 0)
      r.fail(item + " (" + task.name + ")", "has no goal: list one or more under 'goal'");
    for (std::size_t g = 0; g < goal.size(); ++g)
      task.goals.push_back(readGoal(r, goal[g], item + ".goal[" + std::to_string(g) + "]", s));
    int object_goals = 0;
    for (const SceneGoal& g : task.goals) object_goals += g.type == SceneGoal::Type::Object;
    if (object_goals > static_cast<int>(s.objects.bodies.size()))
      r.fail(item, "reaches more objects than objects.bodies has");
    s.tasks.push_back(task);
  }
}

// Keys: up, down, left, right (and space, discrete). Without a `teleop` entry: a 2-D
// continuous action takes right/left on action 0 and up/down on action 1, as the
// built-in pointmass does; discrete moves named like the keys (and "noop" for space) take them.
void readTeleop(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  static const char* const KEYS[5] = {"up", "down", "left", "right", "space"};
  if (!node) {
    if (!s.discrete() && s.commandDim() == 2) {
      s.teleop_push = {std::vector<double>{0, 1}, {0, -1}, {-1, 0}, {1, 0}};
    } else if (s.discrete()) {
      for (int k = 0; k < 5; ++k)
        for (std::size_t m = 0; m < s.move_names.size(); ++m)
          if (s.move_names[m] == (k == 4 ? "noop" : KEYS[k]))
            s.teleop_moves[k] = static_cast<int>(m);
    }
    return;
  }
  if (s.discrete()) {
    r.requireMap(node, "teleop", {"up", "down", "left", "right", "space"});
  } else {
    r.requireMap(node, "teleop", {"up", "down", "left", "right"});
  }
  for (int k = 0; k < 5; ++k) {
    const YAML::Node v = node[KEYS[k]];
    if (!v) continue;
    const std::string item = std::string("teleop.") + KEYS[k];
    if (s.discrete()) {
      const std::string move = r.name(v, item);
      const auto it = std::find(s.move_names.begin(), s.move_names.end(), move);
      if (it == s.move_names.end()) r.fail(item, "no move '" + move + "' in action.moves");
      s.teleop_moves[k] = static_cast<int>(it - s.move_names.begin());
    } else {
      const std::vector<double> push = r.numbers(v, item);
      if (static_cast<int>(push.size()) != s.commandDim())
        r.fail(item, "has " + std::to_string(push.size()) + " values for " +
                         std::to_string(s.commandDim()) + " action dimensions");
      for (double p : push)
        if (p < -1.0 || p > 1.0) r.fail(item, "values must be in [-1, 1]");
      s.teleop_push[k] = push;
    }
  }
}

void readExpert(const SpecReader& r, const YAML::Node& node, SceneSpec& s) {
  r.requireMap(node, "expert", {"kp", "kd", "noise", "damping"});
  if (node["kp"]) s.expert_kp = r.number(node["kp"], "expert.kp");
  if (node["kd"]) s.expert_kd = r.number(node["kd"], "expert.kd");
  if (node["noise"]) s.expert_noise = r.number(node["noise"], "expert.noise");
  if (node["damping"]) s.expert_damping = r.number(node["damping"], "expert.damping");
  if (s.expert_kp <= 0.0 || s.expert_kd < 0.0 || s.expert_noise < 0.0 || s.expert_noise > 1.0 ||
      s.expert_damping < 0.0)
    r.fail("expert", "needs kp > 0, kd >= 0, noise in [0, 1] and damping >= 0");
}

}  // namespace

SceneSpec loadSceneSpec(const std::string& path) {
  const SpecReader r(path);
  const YAML::Node root = r.load();
  if (!root.IsMap()) throw ConfigError(path + ": a scene file must be a YAML map");
  r.requireMap(root, "",
               {"name", "model", "camera", "action", "teleop", "effector", "step_limit",
                "frame_skip", "success", "reset", "objects", "tasks", "expert"});
  SceneSpec s;
  s.path = path;
  s.name = r.name(root["name"], "name");
  if (s.name == "pointmass" || s.name == "pinpad" || s.name == "scene")
    r.fail("name", "'" + s.name + "' is a built-in environment's name");
  const std::string model = r.name(root["model"], "model");
  s.model_path = model[0] == '/' ? model : folderOf(path) + "/" + model;
  readCamera(r, root["camera"], s);
  readAction(r, root["action"], s);
  readTeleop(r, root["teleop"], s);
  s.effector = r.name(root["effector"], "effector");
  s.step_limit = r.integer(root["step_limit"], "step_limit", 1, 100000);
  if (root["frame_skip"]) s.frame_skip = r.integer(root["frame_skip"], "frame_skip", 1, 10000);
  readSuccess(r, root["success"], s);
  if (root["reset"]) readReset(r, root["reset"], s);
  if (root["objects"]) readObjects(r, root["objects"], s);
  readTasks(r, root["tasks"], s);
  if (root["expert"]) readExpert(r, root["expert"], s);
  return s;
}

}  // namespace ssosil_sim
