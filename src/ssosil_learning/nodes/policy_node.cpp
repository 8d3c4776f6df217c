// policy_node: the one-shot policy (PolicySession, policy_session.h) on ROS (PolicyRosPort:
// the sim's or the camera's topics, policy/status). Here: demos played on
// <demo_topic_prefix>/image, /image/compressed, /episode_info (taken when their frames stop
// for ~demo_gap s or on policy/finish_demo) and the services policy/set_demo, finish_demo,
// load_checkpoint, and in camera mode start and stop.
#include <csignal>
#include <tuple>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <ssosil_msgs/LoadCheckpoint.h>
#include <ssosil_msgs/SetDemo.h>
#include <std_srvs/Trigger.h>

#include "ssosil_learning/ros_glue/demo_gatherer.h"
#include "ssosil_learning/ros_glue/policy_params.h"
#include "ssosil_learning/ros_glue/policy_ros_port.h"

namespace ssosil_learning {

class PolicyNode {
 public:
  PolicyNode(ros::NodeHandle& nh, const PolicyNodeOptions& options)
      : port_(nh, options),
        session_(options, port_),
        gatherer_("topic " + options.demo_topic_prefix, options.demo_gap, options.demo_timeout) {
    port_.connect(session_);
    ros::NodeHandle policy(nh, "policy");
    if (session_.cameraMode()) {
      services_.push_back(policy.advertiseService("start", &PolicyNode::onStart, this));
      services_.push_back(policy.advertiseService("stop", &PolicyNode::onStop, this));
    }
    // Large queues: rosbag play may publish a whole demo faster than it is handled.
    const std::string& prefix = options.demo_topic_prefix;
    const std::string demo = prefix + (prefix.back() == '/' ? "" : "/");
    subs_.push_back(nh.subscribe<sensor_msgs::Image>(demo + "image", 2000, [this](const auto& m) {
      gathered(gatherer_.addImage(*m, port_.now()));
    }));
    subs_.push_back(nh.subscribe<sensor_msgs::CompressedImage>(
        demo + "image/compressed", 2000,
        [this](const auto& m) { gathered(gatherer_.addCompressedImage(*m, port_.now())); }));
    subs_.push_back(nh.subscribe<ssosil_msgs::EpisodeInfo>(
        demo + "episode_info", 10,
        [this](const auto& m) { gathered(gatherer_.addInfo(*m, port_.now())); }));
    services_.push_back(policy.advertiseService("set_demo", &PolicyNode::onSetDemo, this));
    services_.push_back(policy.advertiseService("finish_demo", &PolicyNode::onFinishDemo, this));
    services_.push_back(
        policy.advertiseService("load_checkpoint", &PolicyNode::onLoadCheckpoint, this));
    timer_ = nh.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) {
      gathered(gatherer_.poll(port_.now()));
      session_.tick();
    });
    session_.publishStatus();
    ROS_INFO("policy: %s; %s, demos played on %s/{image,episode_info}",
             session_.describeModel().c_str(), port_.actingOn().c_str(), prefix.c_str());
  }

  PolicySession& session() { return session_; }

 private:
  std::string gathered(std::optional<DemoGatherer::Outcome> outcome) {
    if (!outcome) return "";
    if (!outcome->error.empty()) return session_.refuseDemo(outcome->error);
    return session_.offerDemo(std::move(outcome->demo));
  }

  bool onSetDemo(ssosil_msgs::SetDemo::Request& req, ssosil_msgs::SetDemo::Response& res) {
    std::vector<std::string> bags = req.bag_paths;
    if (!req.bag_path.empty()) bags.insert(bags.begin(), req.bag_path);
    const DemoOutcome r = session_.setDemos(bags);
    std::tie(res.success, res.message, res.demos, res.task_id, res.frames) =
        std::tie(r.success, r.message, r.demos, r.task_id, r.frames);
    return true;
  }

  bool onFinishDemo(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    auto outcome = gatherer_.finish();
    if (!outcome) {
      res.success = false;
      res.message = "no demo frames played on " + session_.options().demo_topic_prefix +
                    "/image since the last demo; previous conditioning kept";
      return true;
    }
    res.message = gathered(std::move(outcome));
    res.success = session_.lastError().empty();
    return true;
  }

  bool onLoadCheckpoint(ssosil_msgs::LoadCheckpoint::Request& req,
                        ssosil_msgs::LoadCheckpoint::Response& res) {
    const CheckpointOutcome r = session_.loadCheckpoint(req.checkpoint);
    std::tie(res.success, res.message, res.env, res.step, res.conditioned) =
        std::tie(r.success, r.message, r.env, r.step, r.conditioned);
    return true;
  }

  bool onStart(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    return reply(session_.start(), res);
  }
  bool onStop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    return reply(session_.stop(), res);
  }
  static bool reply(const ServiceOutcome& r, std_srvs::Trigger::Response& res) {
    res.success = r.success;
    res.message = r.message;
    return true;
  }

  PolicyRosPort port_;
  PolicySession session_;
  DemoGatherer gatherer_;
  std::vector<ros::Subscriber> subs_;
  std::vector<ros::ServiceServer> services_;
  ros::WallTimer timer_;
};

}  // namespace ssosil_learning

namespace {
volatile std::sig_atomic_t g_stop_requested = 0;
void onSigint(int) { g_stop_requested = 1; }
}  // namespace

int main(int argc, char** argv) {
  // Our own SIGINT handler: on Ctrl-C (and roslaunch's shutdown) the node still has its
  // connections and tells a robot it drives to stop before it goes.
  ros::init(argc, argv, "policy_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSigint);
  ros::NodeHandle nh;
  try {
    ssosil_learning::PolicyNode node(nh,
                                     ssosil_learning::loadPolicyNodeOptions(ros::NodeHandle("~")));
    ssosil_learning::PolicySession& session = node.session();
    // One callback thread: observations, demos, services and the timer never overlap, and
    // torch's threads plus this one stay within the two cores. Camera mode acts after each
    // round, on the latest frame (frames that came together are acted on once).
    while (ros::ok() && !session.finished() && !g_stop_requested) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
      if (session.cameraMode()) session.driveCamera();
    }
    session.stopRobot();
    ros::WallDuration(0.2).sleep();  // the zero command leaves before the connections close
    ros::shutdown();
    return 0;
  } catch (const std::exception& e) {
    ROS_FATAL("policy_node: %s", e.what());
    return 1;
  }
}
