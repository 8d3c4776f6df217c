#include "ssosil_learning/ros_glue/sim_client.h"

#include <utility>

#include <boost/make_shared.hpp>

namespace ssosil_learning {

SimClient::SimClient(ros::NodeHandle& sim, StatusCallback on_status,
                     ObservationCallback on_observation)
    : on_status_(std::move(on_status)),
      on_observation_(std::move(on_observation)),
      image_sub_(sim, "image", 5, ros::TransportHints().tcpNoDelay()),
      status_sub_(sim, "status", 20, ros::TransportHints().tcpNoDelay()),
      pairs_(10) {
  // Registered before the synchronizer's inputs, so a status is seen before the observation
  // it completes.
  status_sub_.registerCallback(&SimClient::onStatus, this);
  pairs_.connectInput(image_sub_, status_sub_);
  pairs_.registerCallback(&SimClient::onObservation, this);
  action_pub_ = sim.advertise<ssosil_msgs::Action>("action", 10);
}

ssosil_msgs::Action::Ptr SimClient::actionFor(const Status& status, const PolicyAction& action) {
  return actionFor(observationOf(status), action);
}

ssosil_msgs::Action::Ptr SimClient::actionFor(const SimObservation& status,
                                              const PolicyAction& action) {
  auto msg = boost::make_shared<ssosil_msgs::Action>();
  msg->header.stamp.fromNSec(status.stamp_ns);
  msg->observation_seq = status.step;
  if (action.discrete) {
    msg->type = ssosil_msgs::Action::TYPE_DISCRETE;
    msg->discrete = action.index;
  } else {
    msg->type = ssosil_msgs::Action::TYPE_CONTINUOUS;
    msg->continuous = action.continuous;
  }
  return msg;
}

SimObservation SimClient::observationOf(const Status& status) {
  SimObservation o;
  o.episode = status.episode;
  o.step = status.step;
  o.done = status.done;
  o.success = status.success;
  o.task_id = status.task_id;
  o.task_name = status.task_name;
  o.seed = status.seed;
  o.env = status.env;
  o.stamp_ns = status.header.stamp.toNSec();
  return o;
}

SimFrame SimClient::frameOf(const Image& image) {
  SimFrame f;
  f.stamp_ns = image.header.stamp.toNSec();
  f.encoding = image.encoding;
  f.width = static_cast<int>(image.width);
  f.height = static_cast<int>(image.height);
  if (image.encoding == "rgb8" && image.step == image.width * 3 &&
      image.data.size() == static_cast<std::size_t>(image.step) * image.height)
    f.rgb = image.data;
  return f;
}

bool SimClient::waitForSubscriber(double wait_s) const {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wait_s);
  while (action_pub_.getNumSubscribers() == 0 && ros::WallTime::now() < deadline && ros::ok())
    ros::WallDuration(0.01).sleep();
  return action_pub_.getNumSubscribers() > 0;
}

bool SimClient::send(const ssosil_msgs::Action::ConstPtr& action, double wait_s) {
  const bool connected = waitForSubscriber(wait_s);
  action_pub_.publish(action);
  return connected;
}

}  // namespace ssosil_learning
