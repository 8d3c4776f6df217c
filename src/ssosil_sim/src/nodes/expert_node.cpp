// expert_node: drives the sim with a scripted expert through the same `action` topic a
// policy uses, acting on the privileged `state`. It also publishes its clean action on
// `expert_action`: with ~dart_noise > 0 the executed `action` is perturbed (DART) and a
// recorder that records `expert_action` keeps the clean action as the demo's label. With
// ~demonstrator another demonstrator acts instead of the expert (ssosil_sim/demonstrator.h).
#include <optional>
#include <string>

#include <ros/ros.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/SimState.h>

#include "ros_glue/expert_responder.h"
#include "ros_glue/params.h"
#include "ssosil_sim/dart_noise.h"
#include "ssosil_sim/demonstrator.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {

class ExpertNode {
 public:
  ExpertNode(ros::NodeHandle& nh, const DartNoise& noise, const std::string& scene,
             const std::string& demonstrator)
      : responder_(noise, scene, demonstrator) {
    // An action published before the sim's subscription is connected would be lost and the
    // lockstep episode would stall: it waits and goes out when the sim connects.
    action_pub_ = nh.advertise<ssosil_msgs::Action>(
        "action", 100, [this](const ros::SingleSubscriberPublisher& pub) { onConnect(pub); });
    expert_action_pub_ = nh.advertise<ssosil_msgs::Action>("expert_action", 100);
    state_sub_ =
        nh.subscribe("state", 100, &ExpertNode::onState, this, ros::TransportHints().tcpNoDelay());
  }

 private:
  void onState(const ssosil_msgs::SimState::ConstPtr& msg) {
    try {
      const std::uint64_t repeats = responder_.repeatedStates();
      std::optional<ExpertResponder::Answer> answer = responder_.answer(*msg);
      if (!answer) {
        // Rare (a latched state handed over twice while a connection comes up) and harmless.
        if (responder_.repeatedStates() != repeats)
          ROS_INFO(
              "expert_node: state of episode %lu step %u delivered again, not answered (%lu "
              "repeated states so far)",
              static_cast<unsigned long>(msg->episode), msg->step,
              static_cast<unsigned long>(responder_.repeatedStates()));
        return;
      }
      // The label goes out first: a recorder then has it before the sim steps.
      expert_action_pub_.publish(answer->label);
      // Connect callbacks run on this same (single) spinner thread, so a subscriber counted
      // here was either sent this action or gets it from onConnect, never both.
      if (action_pub_.getNumSubscribers() == 0) {
        unsent_ = answer->executed;
        return;
      }
      unsent_.reset();
      action_pub_.publish(answer->executed);
    } catch (const ConfigError& e) {
      // A demonstrator the env does not have: no episode can be answered.
      ROS_FATAL("expert_node: %s", e.what());
      ros::shutdown();
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(1.0, "expert_node: %s", e.what());
    }
  }

  void onConnect(const ros::SingleSubscriberPublisher& pub) {
    if (!unsent_) return;
    pub.publish(*unsent_);
    unsent_.reset();
  }

  ExpertResponder responder_;
  std::optional<ssosil_msgs::Action> unsent_;  // the newest action no subscriber was there for
  ros::Publisher action_pub_;
  ros::Publisher expert_action_pub_;
  ros::Subscriber state_sub_;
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
    std::string scene;  // a scene env's task file; empty for the built-ins
    pnh.param("scene", scene, scene);
    std::string demonstrator = "expert";
    pnh.param("demonstrator", demonstrator, demonstrator);
    // With ~env known (collect.launch gives it) a demonstrator the env lacks fails at once,
    // not at the first episode.
    std::string env;
    pnh.param("env", env, env);
    if (!env.empty() || !scene.empty())
      ssosil_sim::requireDemonstrator(scene.empty() ? env : "scene", demonstrator);
    if (demonstrator != "expert") ROS_INFO("expert_node: demonstrator %s", demonstrator.c_str());
    ssosil_sim::ExpertNode node(nh, noise, scene, demonstrator);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("expert_node: %s", e.what());
    return 1;
  }
  return 0;
}
