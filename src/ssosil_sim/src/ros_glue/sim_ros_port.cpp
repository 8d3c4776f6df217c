#include "ros_glue/sim_ros_port.h"

#include <rosgraph_msgs/Clock.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/SimState.h>

#include "ros_glue/conversions.h"

namespace ssosil_sim {

SimRosPort::SimRosPort(ros::NodeHandle& nh, const SimNodeOptions& options, const Env& env,
                       bool use_sim_time)
    : options_(options), image_transport_(nh) {
  camera_info_ = makeCameraInfo(env.imageWidth(), env.imageHeight(), env.cameraFovyDeg());
  camera_info_.header.frame_id = options_.camera_frame;
  // image_transport offers `image` in every transport whose plugin is installed, beside
  // `camera_info`. It cannot latch (it publishes only to transports that have subscribers),
  // so the connect callbacks give each new subscriber the last observation, as latching does
  // for the other topics: a node connecting while the sim waits in lockstep still gets it.
  camera_pub_ = image_transport_.advertiseCamera(
      "image", 100,
      [this](const image_transport::SingleSubscriberPublisher& pub) {
        if (last_image_) pub.publish(*last_image_);
      },
      image_transport::SubscriberStatusCallback(),
      [this](const ros::SingleSubscriberPublisher& pub) {
        if (last_camera_info_) pub.publish(*last_camera_info_);
      });
  state_pub_ = nh.advertise<ssosil_msgs::SimState>("state", 100, true);
  status_pub_ = nh.advertise<ssosil_msgs::EpisodeStatus>("status", 100, true);
  applied_pub_ = nh.advertise<ssosil_msgs::Action>("action_applied", 100);
  if (use_sim_time) clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, true);
}

void SimRosPort::publishObservation(Env& env, const SimStatus& status) {
  ros::Time stamp;
  stamp.fromNSec(status.stamp_ns);
  // The state goes out before the frame renders: a client that acts on the state (the
  // expert) answers meanwhile (bench/sim_bench.sh: reacher 0.52 -> 0.71 of the raw loop).
  // A render thread of the env's own, to step while the frame renders, measured no faster.
  const EnvState state = env.state();
  auto sim_state = boost::make_shared<ssosil_msgs::SimState>();
  toSimStateMsg(state, env.name(), status.episode, *sim_state);
  sim_state->header.stamp = stamp;
  sim_state->header.frame_id = options_.world_frame;
  state_pub_.publish(sim_state);

  auto image = boost::make_shared<sensor_msgs::Image>();
  toImageMsg(env.image(), *image);
  image->header.stamp = stamp;
  image->header.frame_id = options_.camera_frame;
  image->header.seq = status.step;
  auto camera_info = boost::make_shared<sensor_msgs::CameraInfo>(camera_info_);
  camera_info->header.stamp = stamp;
  last_image_ = image;
  last_camera_info_ = camera_info;
  camera_pub_.publish(image, camera_info);

  geometry_msgs::TransformStamped tf =
      toAgentTransform(state, options_.world_frame, options_.agent_frame);
  tf.header.stamp = stamp;
  tf_broadcaster_.sendTransform(tf);
  status_pub_.publish(toStatusMsg(status));
}

void SimRosPort::publishApplied(const Action& action, std::uint32_t step, std::uint64_t stamp_ns) {
  ssosil_msgs::Action applied = toActionMsg(action, step);
  applied.header.stamp.fromNSec(stamp_ns);
  applied_pub_.publish(applied);
}

void SimRosPort::publishStatus(const SimStatus& status) {
  status_pub_.publish(toStatusMsg(status));
}

void SimRosPort::publishClock(std::uint64_t sim_time_ns) {
  rosgraph_msgs::Clock clock;
  clock.clock.fromNSec(sim_time_ns);
  clock_pub_.publish(clock);
}

std::uint64_t SimRosPort::wallNowNs() { return ros::Time::now().toNSec(); }

void SimRosPort::warnThrottled(const std::string& text) {
  ROS_WARN_THROTTLE(1.0, "%s", text.c_str());
}

}  // namespace ssosil_sim
