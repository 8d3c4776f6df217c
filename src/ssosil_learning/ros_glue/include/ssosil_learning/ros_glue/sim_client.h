#pragma once
// The sim as the policy and evaluator nodes drive it, in lockstep: the image and status of one
// observation paired by their shared stamp (message_filters, exact time), every status as it
// comes (episode bookkeeping), and the action answering an observation.

#include <functional>
#include <string>

#include <message_filters/subscriber.h>
#include <message_filters/time_synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeStatus.h>

#include "ssosil_learning/policy/policy_runner.h"
#include "ssosil_learning/policy/policy_session.h"

namespace ssosil_learning {

class SimClient {
 public:
  using Image = sensor_msgs::Image;
  using Status = ssosil_msgs::EpisodeStatus;
  using StatusCallback = std::function<void(const Status::ConstPtr&)>;
  using ObservationCallback = std::function<void(const Image::ConstPtr&, const Status::ConstPtr&)>;

  // Subscribes <sim>/image and <sim>/status, advertises <sim>/action. Each status reaches
  // `on_status` first, then, once its image is there too, `on_observation`.
  SimClient(ros::NodeHandle& sim, StatusCallback on_status, ObservationCallback on_observation);

  // The action answering `status`'s observation: observation_seq its step, its stamp.
  static ssosil_msgs::Action::Ptr actionFor(const Status& status, const PolicyAction& action);
  static ssosil_msgs::Action::Ptr actionFor(const SimObservation& status,
                                            const PolicyAction& action);
  // The session's view of a status and of an image (pixels copied only when packed rgb8).
  static SimObservation observationOf(const Status& status);
  static SimFrame frameOf(const Image& image);

  // Waits up to `wait_s` for the sim's subscription to the actions; false if none came.
  bool waitForSubscriber(double wait_s) const;
  // Publishes after waitForSubscriber(wait_s): an action sent before the sim's subscription
  // is connected is lost, and the lockstep episode would stall. False if none came.
  bool send(const ssosil_msgs::Action::ConstPtr& action, double wait_s = 5.0);

  const ros::Publisher& actionPublisher() const { return action_pub_; }

 private:
  void onStatus(const Status::ConstPtr& status) { on_status_(status); }
  void onObservation(const Image::ConstPtr& image, const Status::ConstPtr& status) {
    on_observation_(image, status);
  }

  StatusCallback on_status_;
  ObservationCallback on_observation_;
  message_filters::Subscriber<Image> image_sub_;
  message_filters::Subscriber<Status> status_sub_;
  message_filters::TimeSynchronizer<Image, Status> pairs_;
  ros::Publisher action_pub_;
};

}  // namespace ssosil_learning
