// sim_node: one benchmark environment (SimSession, sim_session.h) behind ROS topics and a
// reset service: image + camera_info (image_transport), state, status, action_applied, tf
// and /clock (with /use_sim_time) from SimRosPort; subscribes action; the env's
// description as parameters.
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <ros/ros.h>
#include <ssosil_msgs/Reset.h>

#include "ros_glue/conversions.h"
#include "ros_glue/params.h"
#include "ros_glue/sim_ros_port.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : options_(loadSimNodeOptions(pnh)),
        use_sim_time_(nh.param("/use_sim_time", false)),
        env_(makeEnv(loadEnvConfig(pnh))),
        port_(nh, options_, *env_, use_sim_time_),
        session_(std::move(env_), options_.mode == "lockstep", use_sim_time_, port_) {
    const Env& env = session_.env();
    action_sub_ =
        nh.subscribe("action", 100, &SimNode::onAction, this, ros::TransportHints().tcpNoDelay());
    std::vector<std::string> task_names;
    for (int t = 0; t < env.numTasks(); ++t) task_names.push_back(env.taskName(t));
    nh.setParam("num_tasks", env.numTasks());
    nh.setParam("task_names", task_names);
    nh.setParam("action_type",
                env.actionType() == ActionType::Discrete ? "discrete" : "continuous");
    nh.setParam("action_dim", env.actionDim());
    nh.setParam("env", env.name());  // clients check it before they reset
    reset_srv_ = nh.advertiseService("reset", &SimNode::onReset, this);
    if (options_.mode == "free_running")
      timer_ = nh.createWallTimer(ros::WallDuration(1.0 / options_.rate),
                                  [this](const ros::WallTimerEvent&) { session_.tick(); });
    session_.start();
    if (options_.initial_task >= 0) {
      const ResetOutcome r = session_.reset(options_.initial_task, "",
                                            static_cast<std::uint32_t>(options_.initial_seed));
      if (!r.success) throw ConfigError("~initial_task: " + r.message);
    }
    ROS_INFO("sim_node: env %s (%d tasks, %dx%d images, %d steps max), %s mode, sim time %s",
             env.name().c_str(), env.numTasks(), env.imageWidth(), env.imageHeight(),
             env.maxSteps(), options_.mode.c_str(), use_sim_time_ ? "on" : "off");
  }

 private:
  bool onReset(ssosil_msgs::Reset::Request& req, ssosil_msgs::Reset::Response& res) {
    try {
      const ResetOutcome r = session_.reset(req.task_id, req.task_name, req.seed);
      std::tie(res.success, res.message, res.episode, res.task_name) =
          std::tie(r.success, r.message, r.episode, r.task_name);
      if (!r.success) ROS_WARN("reset refused: %s", r.message.c_str());
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
    }
    return true;
  }

  void onAction(const ssosil_msgs::Action::ConstPtr& msg) {
    Action action;
    std::string error;
    const bool read = fromActionMsg(*msg, action, &error);
    session_.onAction(read ? std::optional<Action>(action) : std::nullopt, error,
                      msg->observation_seq, msg->header.stamp.toNSec());
  }

  SimNodeOptions options_;
  bool use_sim_time_;
  std::unique_ptr<Env> env_;  // until the session owns it
  SimRosPort port_;
  SimSession session_;
  ros::Subscriber action_sub_;
  ros::ServiceServer reset_srv_;
  ros::WallTimer timer_;
};

}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_sim::SimNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node: %s", e.what());
    return 1;
  }
  return 0;
}
