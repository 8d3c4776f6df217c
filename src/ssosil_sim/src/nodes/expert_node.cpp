// expert_node: drives the sim with a scripted expert through the same `action` topic a
// policy uses, acting on the privileged `state`.
#include <memory>

#include <ros/ros.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/SimState.h>

#include "ros_glue/conversions.h"
#include "ssosil_sim/expert.h"

namespace ssosil_sim {

class ExpertNode {
 public:
  explicit ExpertNode(ros::NodeHandle& nh) {
    action_pub_ = nh.advertise<ssosil_msgs::Action>("action", 100);
    state_sub_ = nh.subscribe("state", 100, &ExpertNode::onState, this,
                              ros::TransportHints().tcpNoDelay());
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
        episode_ = msg->episode;
      }
      auto action = boost::make_shared<ssosil_msgs::Action>(
          toActionMsg(expert_->act(toEnvState(*msg)), msg->step));
      action->header.stamp = msg->header.stamp;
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
  ros::Subscriber state_sub_;
  std::unique_ptr<Expert> expert_;
  std::string env_;
  std::uint64_t episode_ = 0;
};

}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "expert_node");
  ros::NodeHandle nh;
  try {
    ssosil_sim::ExpertNode node(nh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("expert_node: %s", e.what());
    return 1;
  }
  return 0;
}
