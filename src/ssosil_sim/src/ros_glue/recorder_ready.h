#pragma once

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include <ros/ros.h>

namespace ssosil_sim {

// Waits up to 30 s for the recorder's recorder_ready in `nh` (throws ConfigError if none
// comes), then up to 30 s more until each of `links` (subscriptions to the recorder's
// answers) has its publisher: under load they can connect after recorder_ready, and a lost
// episode_recorded means a retry that writes the episode twice. Returns the (task, seed) of
// the episodes of the sim's env (its `env` parameter) that the recorder's directory holds.
std::set<std::pair<int, std::uint32_t>> waitForRecorder(
    const ros::NodeHandle& nh, const std::vector<const ros::Subscriber*>& links);

}  // namespace ssosil_sim
