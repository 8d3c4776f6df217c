#pragma once
// What the node tests (rostest gtests) of every ssosil package share: bounded waits, made
// connections, a log of every message of a topic, a shell-command runner, and the test
// main().

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcClient.h>

namespace ssosil_testing {

// Wall seconds; every wait is bounded, and the bound only matters when a test fails.
inline constexpr double WAIT_S = 30.0;

// Polls until `done()` holds (so it also works for connection counts); false on timeout or
// shutdown (also usable without ros::init, by unit tests).
inline bool waitUntil(const std::function<bool()>& done, double timeout_s = WAIT_S) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline || (ros::isInitialized() && !ros::ok()))
      return false;
    ros::WallDuration(0.01).sleep();
  }
  return true;
}

// Calls `method` of the node `node`'s own XML-RPC API (getBusInfo, getPid, ...) with this
// node as the caller; false when the node is unknown or does not answer.
inline bool callNode(const std::string& node, const std::string& method,
                     XmlRpc::XmlRpcValue& result) {
  XmlRpc::XmlRpcValue args, reply, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, reply, payload, false)) return false;
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue call_args;
  call_args[0] = ros::this_node::getName();
  // [code, status, value] as the slave API says; roscpp's getBusStats answers with the value
  // alone ([publish stats, subscribe stats]).
  return client.execute(method.c_str(), call_args, result) &&
         result.getType() == XmlRpc::XmlRpcValue::TypeArray && result.size() >= 2;
}

// The process id of the node `node` (to signal it as roslaunch does); -1 if unknown.
inline int pidOf(const std::string& node) {
  XmlRpc::XmlRpcValue result;
  if (!callNode(node, "getPid", result) || result.size() < 3) return -1;
  return static_cast<int>(result[2]);
}

// Whether the node `publisher` has its connection for `topic` to the node `subscriber` (by
// the publisher's own bus info, as `rosnode info` shows it).
inline bool sendsTo(const std::string& publisher, const std::string& topic,
                    const std::string& subscriber) {
  XmlRpc::XmlRpcValue bus;
  if (!callNode(publisher, "getBusInfo", bus) || bus.size() < 3) return false;
  XmlRpc::XmlRpcValue& links = bus[2];  // [id, destination, direction, transport, topic, ...]
  for (int i = 0; i < links.size(); ++i)
    if (links[i].size() >= 5 && static_cast<std::string>(links[i][2]) == "o" &&
        static_cast<std::string>(links[i][1]) == subscriber &&
        static_cast<std::string>(links[i][4]) == topic)
      return true;
  return false;
}

// Whether every publisher of `topic` (at least one) is connected to the node `subscriber`.
// The master lists a subscription before its connections are made, and what is published
// meanwhile never reaches the subscriber: wait for this instead of sleeping.
inline bool publishersConnected(const std::string& topic, const std::string& subscriber) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, false)) return false;
  XmlRpc::XmlRpcValue& pubs = payload[0];  // [[topic, [node, ...]], ...]
  for (int i = 0; i < pubs.size(); ++i) {
    if (static_cast<std::string>(pubs[i][0]) != topic) continue;
    XmlRpc::XmlRpcValue& nodes = pubs[i][1];
    if (nodes.size() == 0) return false;
    for (int j = 0; j < nodes.size(); ++j)
      if (!sendsTo(static_cast<std::string>(nodes[j]), topic, subscriber)) return false;
    return true;
  }
  return false;
}

// The message bytes a roscpp node `subscriber` has received on `topic` from all its
// publishers (getBusStats: the serializationLength of each message); -1 if the node does not
// answer or does not subscribe. Compare with the messages sent to know that a recorder has
// them all, instead of sleeping.
inline long bytesReceived(const std::string& subscriber, const std::string& topic) {
  XmlRpc::XmlRpcValue stats;
  if (!callNode(subscriber, "getBusStats", stats) || stats.size() != 2) return -1;
  // [[topic, [[connection, bytes, messages, drops, connected], ...]], ...]
  XmlRpc::XmlRpcValue& subscriptions = stats[1];
  for (int i = 0; i < subscriptions.size(); ++i) {
    if (static_cast<std::string>(subscriptions[i][0]) != topic) continue;
    long bytes = 0;
    XmlRpc::XmlRpcValue& links = subscriptions[i][1];
    for (int j = 0; j < links.size(); ++j) bytes += static_cast<int>(links[j][1]);
    return bytes;
  }
  return -1;
}

// Every message of one topic, in arrival order, with bounded waits.
template <class Msg>
class MessageLog {
 public:
  void subscribe(ros::NodeHandle& nh, const std::string& topic) {
    sub_ = nh.subscribe(topic, 1000, &MessageLog::onMessage, this);
  }
  const ros::Subscriber& subscriber() const { return sub_; }

  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return msgs_.size();
  }
  std::vector<Msg> all() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return msgs_;
  }
  std::optional<Msg> latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msgs_.empty()) return std::nullopt;
    return msgs_.back();
  }

  // The first message at index >= `first` that satisfies `pred`.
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
  // The first message of the whole log that satisfies `pred`.
  std::optional<Msg> waitFor(const std::function<bool(const Msg&)>& pred,
                             double timeout_s = WAIT_S) const {
    return waitFor(0, pred, timeout_s);
  }
  // Any message at index >= `first`.
  std::optional<Msg> waitForNext(std::size_t first, double timeout_s = WAIT_S) const {
    return waitFor(
        first, [](const Msg&) { return true; }, timeout_s);
  }
  // The first message stamped `stamp` (messages with a header).
  std::optional<Msg> waitForStamp(const ros::Time& stamp, double timeout_s = WAIT_S) const {
    return waitFor(
        0, [&](const Msg& m) { return m.header.stamp == stamp; }, timeout_s);
  }
  // The latest message or a later one that satisfies `pred`.
  std::optional<Msg> waitLatest(const std::function<bool(const Msg&)>& pred,
                                double timeout_s = WAIT_S) const {
    const std::size_t n = size();
    return waitFor(n > 0 ? n - 1 : 0, pred, timeout_s);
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

// A finished shell command: its pclose status and what it printed on stdout (add 2>&1 to
// the command for stderr).
struct CommandRun {
  int status = -1;
  std::string output;

  bool exited() const { return status != -1 && WIFEXITED(status); }  // not by a signal
  int exitCode() const { return exited() ? WEXITSTATUS(status) : -1; }
};

// Runs `command` through /bin/sh and waits for it; bound it with `timeout` in the command.
inline CommandRun runCommand(const std::string& command) {
  CommandRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "popen failed for: " << command;
    return run;
  }
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) run.output.append(buf.data(), n);
  run.status = ::pclose(pipe);
  return run;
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

}  // namespace ssosil_testing
