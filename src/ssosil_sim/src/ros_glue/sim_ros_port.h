#pragma once
// SimSession's port on ROS: the observation (state, then image + camera_info through
// image_transport, tf, status), action_applied and /clock.

#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/transform_broadcaster.h>

#include "ros_glue/params.h"
#include "ssosil_sim/sim_session.h"

namespace ssosil_sim {

class SimRosPort : public SimPort {
 public:
  // Advertises in `nh`; camera_info fits `env`'s camera. /clock only with `use_sim_time`.
  SimRosPort(ros::NodeHandle& nh, const SimNodeOptions& options, const Env& env, bool use_sim_time);

  void publishObservation(Env& env, const SimStatus& status) override;
  void publishApplied(const Action& action, std::uint32_t step, std::uint64_t stamp_ns) override;
  void publishStatus(const SimStatus& status) override;
  void publishClock(std::uint64_t sim_time_ns) override;
  std::uint64_t wallNowNs() override;
  void warnThrottled(const std::string& text) override;

 private:
  SimNodeOptions options_;
  sensor_msgs::CameraInfo camera_info_;
  image_transport::ImageTransport image_transport_;
  image_transport::CameraPublisher camera_pub_;
  sensor_msgs::ImageConstPtr last_image_;  // for subscribers that connect later
  sensor_msgs::CameraInfoConstPtr last_camera_info_;
  ros::Publisher state_pub_, status_pub_, applied_pub_, clock_pub_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
};

}  // namespace ssosil_sim
