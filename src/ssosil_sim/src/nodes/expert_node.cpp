// expert_node: drives the sim with a scripted expert through the same `action` topic a
// policy uses, acting on the privileged `state`. It also publishes its clean action on
// `expert_action`: with ~dart_noise > 0 the executed `action` is perturbed (DART) and a
// recorder that records `expert_action` keeps the clean action as the demo's label.
#include <memory>

#include <ros/ros.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/SimState.h>

#include "ros_glue/conversions.h"
#include "ros_glue/params.h"
#include "ssosil_sim/dart_noise.h"
#include "ssosil_sim/expert.h"

namespace ssosil_sim {

class ExpertNode {
 public:
  ExpertNode(ros::NodeHandle& nh, const DartNoise& noise) : noise_(noise) {
    action_pub_ = nh.advertise<ssosil_msgs::Action>("action", 100);
    expert_action_pub_ = nh.advertise<ssosil_msgs::Action>("expert_action", 100);
    state_sub_ =
        nh.subscribe("state", 100, &ExpertNode::onState, this, ros::TransportHints().tcpNoDelay());
  }

 private:
  void onState(const ssosil_msgs::SimState::ConstPtr& msg) {
    if (msg->done) return;
    try {
      if (!expert_ || msg->env != env_) {
        expert_ = makeExpert(msg->env);
        env_ = msg->env;
      }
      if (msg->episode != episode_) {
        // Seeding by the episode seed makes a whole demo a function of (task, seed).
        expert_->reset(msg->seed);
        noise_.reset(msg->seed);
        episode_ = msg->episode;
      }
      const Action clean = expert_->act(toEnvState(*msg));
      auto label = boost::make_shared<ssosil_msgs::Action>(toActionMsg(clean, msg->step));
      label->header.stamp = msg->header.stamp;
      auto action =
          boost::make_shared<ssosil_msgs::Action>(toActionMsg(noise_.perturb(clean), msg->step));
      action->header.stamp = msg->header.stamp;
      // The label goes out first: a recorder then has it before the sim steps.
      expert_action_pub_.publish(label);
      // An action published before the sim's subscription connects is lost, and in
      // lockstep the episode would stall; connections are made off the callback thread.
      for (int i = 0; i < 500 && action_pub_.getNumSubscribers() == 0 && ros::ok(); ++i)
        ros::WallDuration(0.01).sleep();
      action_pub_.publish(action);
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(1.0, "expert_node: %s", e.what());
    }
  }

  ros::Publisher action_pub_;
  ros::Publisher expert_action_pub_;
  ros::Subscriber state_sub_;
  DartNoise noise_;
  std::unique_ptr<Expert> expert_;
  std::string env_;
  std::uint64_t episode_ = 0;
};

}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "expert_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    const ssosil_sim::DartNoise noise = ssosil_sim::loadDartNoise(pnh);
    if (noise.enabled())
      ROS_INFO("expert_node: DART noise %.3f on the executed action", noise.level());
    ssosil_sim::ExpertNode node(nh, noise);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("expert_node: %s", e.what());
    return 1;
  }
  return 0;
}
