#pragma once

// Test support for the policy node tests: a client of one policy_node's services and status
// (bounded waits and message logs from ssosil_testing).

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_msgs/LoadCheckpoint.h>
#include <ssosil_msgs/PolicyStatus.h>
#include <ssosil_msgs/SetDemo.h>
#include <ssosil_testing/node_test.h>

namespace ssosil_learning {
namespace test {

using ssosil_testing::MessageLog;
using ssosil_testing::runNodeTests;
using ssosil_testing::WAIT_S;
using ssosil_testing::waitUntil;

// Client side of one policy_node (services and status under <ns>/policy).
class PolicyClient {
 public:
  explicit PolicyClient(const std::string& ns) : nh_(ns) {
    status.subscribe(nh_, "policy/status");
    set_demo_ = nh_.serviceClient<ssosil_msgs::SetDemo>("policy/set_demo");
    load_ = nh_.serviceClient<ssosil_msgs::LoadCheckpoint>("policy/load_checkpoint");
  }
  bool connect() {
    return set_demo_.waitForExistence(ros::Duration(WAIT_S)) &&
           load_.waitForExistence(ros::Duration(WAIT_S)) &&
           status.waitFor(0, [](const ssosil_msgs::PolicyStatus&) { return true; }).has_value();
  }
  ssosil_msgs::SetDemo::Response setDemo(const std::string& bag) {
    ssosil_msgs::SetDemo srv;
    srv.request.bag_path = bag;
    EXPECT_TRUE(set_demo_.call(srv)) << "set_demo call failed";
    return srv.response;
  }
  ssosil_msgs::SetDemo::Response setDemos(const std::vector<std::string>& bags) {
    ssosil_msgs::SetDemo srv;
    srv.request.bag_paths = bags;
    EXPECT_TRUE(set_demo_.call(srv)) << "set_demo call failed";
    return srv.response;
  }
  ssosil_msgs::LoadCheckpoint::Response load(const std::string& checkpoint) {
    ssosil_msgs::LoadCheckpoint srv;
    srv.request.checkpoint = checkpoint;
    EXPECT_TRUE(load_.call(srv)) << "load_checkpoint call failed";
    return srv.response;
  }
  // The status once it reflects `conditionings` accepted demos.
  std::optional<ssosil_msgs::PolicyStatus> waitConditionings(std::uint32_t n,
                                                             double timeout_s = WAIT_S) {
    return status.waitLatest(
        [&](const ssosil_msgs::PolicyStatus& s) { return s.conditionings >= n; }, timeout_s);
  }
  // The status once its last_error names `needle`: the refusal of a call just made. A
  // status that merely came after the call may have been published before it (under load).
  std::optional<ssosil_msgs::PolicyStatus> waitError(const std::string& needle,
                                                     double timeout_s = WAIT_S) {
    return status.waitLatest(
        [&](const ssosil_msgs::PolicyStatus& s) {
          return s.last_error.find(needle) != std::string::npos;
        },
        timeout_s);
  }
  ssosil_msgs::PolicyStatus current() {
    // A fresh message (published on every change and every second).
    const std::size_t n = status.size();
    auto s = status.waitFor(
        n, [](const ssosil_msgs::PolicyStatus&) { return true; }, 3.0);
    return s ? *s : status.latest().value_or(ssosil_msgs::PolicyStatus());
  }

  MessageLog<ssosil_msgs::PolicyStatus> status;

 private:
  ros::NodeHandle nh_;
  ros::ServiceClient set_demo_, load_;
};

inline std::string contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos ? "" : "'" + text + "' lacks '" + needle + "'";
}

}  // namespace test
}  // namespace ssosil_learning
