#include "ssosil_learning/ros_glue/policy_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

PolicyNodeOptions loadPolicyNodeOptions(const ros::NodeHandle& pnh) {
  PolicyNodeOptions o;
  pnh.param("base_dir", o.base_dir, o.base_dir);
  pnh.param("checkpoint", o.checkpoint, o.checkpoint);
  std::string demo;
  pnh.param("demo", demo, demo);
  pnh.param("demo_image_topic", o.demo_image_topic, o.demo_image_topic);
  o.checkpoint = resolvePath(o.base_dir, o.checkpoint);
  for (const auto& d : parseStringList(demo)) o.demos.push_back(resolvePath(o.base_dir, d));
  pnh.param("demo_topic_prefix", o.demo_topic_prefix, o.demo_topic_prefix);
  pnh.param("sim_ns", o.sim_ns, o.sim_ns);
  pnh.param("env", o.env, o.env);
  pnh.param("threads", o.threads, o.threads);
  pnh.param("precision", o.precision, o.precision);
  pnh.param("image_width", o.image_width, o.image_width);
  pnh.param("image_height", o.image_height, o.image_height);
  pnh.param("stuck_timeout", o.stuck_timeout, o.stuck_timeout);
  pnh.param("demo_gap", o.demo_gap, o.demo_gap);
  pnh.param("demo_timeout", o.demo_timeout, o.demo_timeout);
  pnh.param("status_period", o.status_period, o.status_period);
  pnh.param("episodes", o.episodes, o.episodes);
  pnh.param("task", o.task, o.task);
  double seed = static_cast<double>(o.seed);  // XmlRpc ints are 32-bit: seeds may not fit
  if (pnh.hasParam("seed")) {
    XmlRpc::XmlRpcValue v;
    pnh.getParam("seed", v);
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
      seed = static_cast<int>(v);
    else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
      seed = static_cast<double>(v);
    else if (v.getType() == XmlRpc::XmlRpcValue::TypeString)
      seed = std::stod(static_cast<std::string>(v));
    else
      throw ConfigError("~seed must be an integer");
  }
  o.seed = static_cast<long>(seed);
  pnh.param("exit_when_done", o.exit_when_done, o.exit_when_done);
  pnh.param("robot", o.robot, o.robot);
  o.robot = resolvePath(o.base_dir, o.robot);
  pnh.param("camera_topic", o.camera_topic, o.camera_topic);
  pnh.param("image_transport", o.image_transport, o.image_transport);
  pnh.param("action_topic", o.action_topic, o.action_topic);
  pnh.param("rate", o.rate, o.rate);
  pnh.param("frame_timeout", o.frame_timeout, o.frame_timeout);
  o.validate();
  return o;
}

namespace {

// A parameter that may be a comma string, a YAML list or a single scalar, as text items.
std::vector<std::string> listParam(const ros::NodeHandle& pnh, const std::string& name) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam(name, v)) return {};
  std::vector<std::string> out;
  auto scalar = [&](XmlRpc::XmlRpcValue& x) -> std::string {
    switch (x.getType()) {
      case XmlRpc::XmlRpcValue::TypeInt:
        return std::to_string(static_cast<int>(x));
      case XmlRpc::XmlRpcValue::TypeString:
        return static_cast<std::string>(x);
      default:
        throw ConfigError("~" + name + ": expected a comma list, a list or a scalar");
    }
  };
  if (v.getType() == XmlRpc::XmlRpcValue::TypeArray) {
    for (int i = 0; i < v.size(); ++i) out.push_back(scalar(v[i]));
    return out;
  }
  return parseStringList(scalar(v));
}

}  // namespace

EvalConfig loadEvalConfig(const ros::NodeHandle& pnh) {
  EvalConfig c;
  pnh.param("env", c.env, c.env);
  pnh.param("policy", c.policy, c.policy);
  c.checkpoints = listParam(pnh, "checkpoint");
  pnh.param("dataset", c.dataset_dir, c.dataset_dir);
  pnh.param("labels", c.labels_file, c.labels_file);
  if (c.labels_file.empty() && !c.dataset_dir.empty())
    c.labels_file = c.dataset_dir + "/labels.yaml";
  pnh.param("demos", c.demos_dir, c.demos_dir);
  pnh.param("trials", c.trials, c.trials);
  if (pnh.hasParam("seeds")) {
    c.seeds.clear();
    for (const std::string& s : listParam(pnh, "seeds"))
      for (int x : parseIntList("~seeds", s)) c.seeds.push_back(x);
  }
  pnh.param("out", c.out_dir, c.out_dir);
  pnh.param("threads", c.threads, c.threads);
  pnh.param("precision", c.precision, c.precision);
  pnh.param("episode_timeout", c.episode_timeout, c.episode_timeout);
  pnh.param("sim_ns", c.sim_ns, c.sim_ns);
  pnh.param("videos", c.videos, c.videos);
  pnh.param("demos_per_trial", c.demos_per_trial, c.demos_per_trial);
  std::string base_dir;
  pnh.param("base_dir", base_dir, base_dir);
  for (std::string& ck : c.checkpoints) ck = resolvePath(base_dir, ck);
  c.dataset_dir = resolvePath(base_dir, c.dataset_dir);
  c.labels_file = resolvePath(base_dir, c.labels_file);
  if (!c.demos_dir.empty()) c.demos_dir = resolvePath(base_dir, c.demos_dir);
  c.out_dir = resolvePath(base_dir, c.out_dir);
  c.validate();
  return c;
}

}  // namespace ssosil_learning
