#pragma once

// Test support for the policy node tests: bounded waits, a recorder of every message of a
// topic, and a client of one policy_node's services and status.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_msgs/LoadCheckpoint.h>
#include <ssosil_msgs/PolicyStatus.h>
#include <ssosil_msgs/SetDemo.h>

namespace ssosil_learning {
namespace test {

inline constexpr double WAIT_S = 15.0;  // wall seconds; every wait is bounded

inline bool waitUntil(const std::function<bool()>& done, double timeout_s = WAIT_S) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline || !ros::ok()) return false;
    ros::WallDuration(0.01).sleep();
  }
  return true;
}

// Every message of one topic, in arrival order, with bounded waits.
template <class Msg>
class Recorder {
 public:
  void subscribe(ros::NodeHandle& nh, const std::string& topic) {
    sub_ = nh.subscribe(topic, 1000, &Recorder::onMessage, this);
  }
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return msgs_.size();
  }
  std::optional<Msg> latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msgs_.empty()) return std::nullopt;
    return msgs_.back();
  }
  // The first message at index >= first satisfying pred.
  std::optional<Msg> waitFor(std::size_t first, const std::function<bool(const Msg&)>& pred,
                             double timeout_s = WAIT_S) const {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    std::unique_lock<std::mutex> lock(mutex_);
    for (std::size_t next = first;;) {
      for (; next < msgs_.size(); ++next)
        if (pred(msgs_[next])) return msgs_[next];
      if (cv_.wait_until(lock, deadline) == std::cv_status::timeout) {
        for (; next < msgs_.size(); ++next)
          if (pred(msgs_[next])) return msgs_[next];
        return std::nullopt;
      }
    }
  }
  // Waits for a message after `first` (or the latest one) that satisfies pred.
  std::optional<Msg> waitLatest(const std::function<bool(const Msg&)>& pred,
                                double timeout_s = WAIT_S) const {
    std::size_t first = size();
    first = first > 0 ? first - 1 : 0;
    return waitFor(first, pred, timeout_s);
  }

 private:
  void onMessage(const typename Msg::ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      msgs_.push_back(*msg);
    }
    cv_.notify_all();
  }
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::vector<Msg> msgs_;
  ros::Subscriber sub_;
};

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
  ssosil_msgs::PolicyStatus current() {
    // A fresh message (published on every change and every second).
    const std::size_t n = status.size();
    auto s = status.waitFor(
        n, [](const ssosil_msgs::PolicyStatus&) { return true; }, 3.0);
    return s ? *s : status.latest().value_or(ssosil_msgs::PolicyStatus());
  }

  Recorder<ssosil_msgs::PolicyStatus> status;

 private:
  ros::NodeHandle nh_;
  ros::ServiceClient set_demo_, load_;
};

inline std::string contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos ? "" : "'" + text + "' lacks '" + needle + "'";
}

// The main() of a node test: gtest, ros::init as `name`, callbacks on two spinner threads.
inline int runNodeTests(int argc, char** argv, const char* name) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, name);
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return rc;
}

}  // namespace test
}  // namespace ssosil_learning
