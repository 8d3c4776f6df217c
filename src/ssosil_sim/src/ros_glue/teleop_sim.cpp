#include "ros_glue/teleop_sim.h"

#include <utility>

#include <ros/topic.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/RecorderReady.h>
#include <boost/make_shared.hpp>

#include "ros_glue/conversions.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {

TeleopSim::TeleopSim(const ros::NodeHandle& sim, StatusCallback on_status)
    : sim_(sim), on_status_(std::move(on_status)) {
  action_pub_ = sim_.advertise<ssosil_msgs::Action>("action", 100);
  status_sub_ =
      sim_.subscribe("status", 100, &TeleopSim::onStatus, this, ros::TransportHints().tcpNoDelay());
  reset_ = ssosil_msgs::ResetClient(sim_);
}

void TeleopSim::waitUntilReady(const std::string& env, bool wait_for_recorder) {
  if (!reset_.waitForService(30.0))
    throw ConfigError("no reset service at " + reset_.name() + " after 30 s (is the sim up?)");
  // sim_node sets `env` in its namespace before it offers `reset`.
  std::string sim_env;
  if (sim_.getParam("env", sim_env) && sim_env != env)
    throw ConfigError("~env is " + env + " but the sim in " + sim_.getNamespace() + " runs " +
                      sim_env);
  if (wait_for_recorder && !ros::topic::waitForMessage<ssosil_msgs::RecorderReady>(
                               "recorder_ready", sim_, ros::Duration(30.0)))
    throw ConfigError("no recorder on " + sim_.resolveName("recorder_ready") + " after 30 s");
}

bool TeleopSim::reset(int task_id, std::uint32_t seed, ssosil_msgs::Reset::Response* response,
                      std::string* error) {
  ssosil_msgs::Reset srv;
  srv.request.task_id = task_id;
  srv.request.seed = seed;
  if (!reset_.call(srv, error)) return false;
  *response = srv.response;
  return true;
}

void TeleopSim::send(const teleop::TeleopSession::Answer& answer) {
  auto msg = boost::make_shared<ssosil_msgs::Action>(toActionMsg(answer.action, answer.step));
  msg->header.stamp.fromNSec(answer.stamp_ns);
  action_pub_.publish(msg);
}

}  // namespace ssosil_sim
