// state_markers_node: the sim's privileged state, its episode status and (when a policy
// runs) the policy's status as rviz markers on <sim_ns>/markers (latched, so an rviz started
// later still gets the scene).
#include <optional>

#include <ros/ros.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/PolicyStatus.h>
#include <ssosil_msgs/SimState.h>
#include <visualization_msgs/MarkerArray.h>

#include "ros_glue/params.h"
#include "ros_glue/state_markers.h"
#include "ssosil_sim/point_mass_env.h"

namespace ssosil_sim {

class StateMarkersNode {
 public:
  StateMarkersNode(ros::NodeHandle& nh, const StateMarkersOptions& options) : options_(options) {
    ros::NodeHandle sim(nh, options_.sim_ns);
    markers_pub_ = sim.advertise<visualization_msgs::MarkerArray>("markers", 10, true);
    state_sub_ = sim.subscribe("state", 10, &StateMarkersNode::onState, this);
    status_sub_ = sim.subscribe("status", 10, &StateMarkersNode::onStatus, this);
    policy_sub_ = nh.subscribe(options_.policy_status_topic, 10, &StateMarkersNode::onPolicy, this);
  }

 private:
  void onState(const ssosil_msgs::SimState::ConstPtr& msg) {
    state_ = *msg;
    publish();
  }
  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& msg) {
    status_ = *msg;
    publish();
  }
  void onPolicy(const ssosil_msgs::PolicyStatus::ConstPtr& msg) {
    policy_ = *msg;
    publish();
  }

  void publish() {
    // The status carries the radius; until one arrives, the env's default.
    const double radius = status_ ? status_->success_radius : point_mass::OBJECT_RADIUS;
    visualization_msgs::MarkerArray markers;
    if (state_) markers = toStateMarkers(*state_, radius);
    const std::string env = state_ ? state_->env : status_ ? status_->env : "";
    const std::string frame =
        state_ && !state_->header.frame_id.empty() ? state_->header.frame_id : options_.frame_id;
    const ros::Time stamp = state_ ? state_->header.stamp : ros::Time();
    markers.markers.push_back(toInfoMarker(
        env, infoText(status_ ? &*status_ : nullptr, policy_ ? &*policy_ : nullptr), frame, stamp));
    markers_pub_.publish(markers);
  }

  StateMarkersOptions options_;
  std::optional<ssosil_msgs::SimState> state_;
  std::optional<ssosil_msgs::EpisodeStatus> status_;
  std::optional<ssosil_msgs::PolicyStatus> policy_;
  ros::Publisher markers_pub_;
  ros::Subscriber state_sub_, status_sub_, policy_sub_;
};

}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "state_markers_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_sim::StateMarkersNode node(nh, ssosil_sim::loadStateMarkersOptions(pnh));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("state_markers_node: %s", e.what());
    return 1;
  }
  return 0;
}
