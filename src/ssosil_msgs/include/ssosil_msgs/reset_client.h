#pragma once
// The sim's `reset` service as every node that starts episodes calls it (the collector, the
// evaluator, the policy's own episodes, teleop): one persistent connection, made again once
// when a call fails (the connection broke, e.g. the sim restarted), and one error text for a
// failed call and for the sim's refusal. Header only, so the sim's and the learner's nodes
// share it without linking each other.

#include <string>

#include <ros/node_handle.h>
#include <ros/service.h>
#include <ros/service_client.h>
#include <ssosil_msgs/Reset.h>

namespace ssosil_msgs {

class ResetClient {
 public:
  ResetClient() = default;
  // `sim`: the namespace the sim offers `reset` in.
  explicit ResetClient(const ros::NodeHandle& sim) : sim_(sim), name_(sim.resolveName("reset")) {}

  const std::string& name() const { return name_; }
  bool exists() const { return !name_.empty() && ros::service::exists(name_, false); }
  bool waitForService(double timeout_s) const {
    return !name_.empty() && ros::service::waitForService(name_, ros::Duration(timeout_s));
  }

  // Resets the sim to `srv.request`; false with *error ("the reset call to NAME failed", or
  // "reset refused: <the sim's message>") otherwise.
  bool call(Reset& srv, std::string* error) {
    if (name_.empty()) return fail("no reset service set", error);
    if (!client_.isValid() || !client_.call(srv)) {
      client_ = sim_.serviceClient<Reset>("reset", true);  // a broken connection, once more
      if (!client_.call(srv)) {
        client_ = ros::ServiceClient();
        return fail("the reset call to " + name_ + " failed", error);
      }
    }
    if (!srv.response.success) return fail("reset refused: " + srv.response.message, error);
    return true;
  }

 private:
  static bool fail(const std::string& why, std::string* error) {
    if (error) *error = why;
    return false;
  }

  ros::NodeHandle sim_;
  std::string name_;
  ros::ServiceClient client_;
};

}  // namespace ssosil_msgs
