#pragma once
// The closed-loop evaluation's port on ROS (EvalPort over sim_node): the sim's reset
// service, its image and status paired by stamp (SimClient), its state for the distance
// columns, and the action answering observation_seq = status.step with the observation's
// stamp, as policy_node drives it. Callbacks may run on another thread than observe().

#include <condition_variable>
#include <memory>
#include <mutex>

#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/SimState.h>
#include <ssosil_msgs/reset_client.h>

#include "ssosil_learning/policy/evaluator.h"
#include "ssosil_learning/ros_glue/sim_client.h"

namespace ssosil_learning {

class EvalRosPort : public EvalPort {
 public:
  // The sim's names resolve in `nh`/config.sim_ns.
  EvalRosPort(ros::NodeHandle& nh, const EvalConfig& config);

  ActionSpace connect() override;
  // By name where the labels name their tasks (the sim finds the id), else by id.
  bool reset(const EvalTrial& trial, std::string* error) override;
  bool observe(std::uint32_t step, Clock::time_point deadline, TrialObservation* out) override;
  void act(const PolicyAction& action) override;
  bool interrupted() const override;
  void info(const std::string& text) override;
  void warn(const std::string& text) override;

 private:
  template <class P>
  void keep(P& slot, const P& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      slot = msg;
    }
    cv_.notify_all();
  }

  EvalConfig config_;
  std::unique_ptr<SimClient> sim_;
  ros::Subscriber state_sub_;
  ssosil_msgs::ResetClient reset_;
  std::uint64_t episode_ = 0;

  std::mutex mutex_;
  std::condition_variable cv_;
  sensor_msgs::Image::ConstPtr image_;
  SimClient::Status::ConstPtr status_;
  ssosil_msgs::SimState::ConstPtr state_;
  SimClient::Status::ConstPtr status_seen_;  // of the last observation returned
  sensor_msgs::Image::ConstPtr image_seen_;
};

}  // namespace ssosil_learning
