#pragma once
// File and collection helpers shared by the system tests (test_collect, test_eval,
// test_learner).
#include <cstddef>
#include <fstream>
#include <iterator>
#include <string>

#include <ros/ros.h>
#include <ssosil_msgs/CollectionSummary.h>
#include <ssosil_testing/node_test.h>

namespace ssosil_test {

inline int lineCount(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The last `chars` characters of a log, for failure messages.
inline std::string tail(const std::string& path, std::size_t chars = 3000) {
  const std::string text = readFile(path);
  return text.size() > chars ? text.substr(text.size() - chars) : text;
}

// Waits (bounded, wall clock: sim time stops with the collection) for the latched summary a
// collector publishes when its episodes are recorded; empty when every episode was, else
// what went wrong, for the failure message. Needs a spinner on the global callback queue.
inline std::string waitForCollection(const std::string& ns, double timeout_s,
                                     ssosil_msgs::CollectionSummary* out = nullptr) {
  ros::NodeHandle nh;
  ssosil_testing::MessageLog<ssosil_msgs::CollectionSummary> log;
  log.subscribe(nh, ns + "/collection_summary");
  const auto summary = log.waitForNext(0, timeout_s);
  if (!summary)
    return "no " + ns + "/collection_summary within " + std::to_string(timeout_s) +
           " s: the collection hangs";
  if (out) *out = *summary;
  if (summary->failed == 0) return "";
  std::string why = std::to_string(summary->failed) + " episodes lost:";
  for (const std::string& f : summary->failed_episodes) why += "\n  " + f;
  return why;
}

}  // namespace ssosil_test
