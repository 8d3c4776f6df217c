#pragma once

#include <string>

#include <ros/node_handle.h>

namespace ssosil_sim {

// The launch of parallel workers ends when a required node exits: a worker that is done
// announces `worker` on `topic` (latched) and returns once all `workers` have (or at
// shutdown), logging every 30 s who it waits for; `label` prefixes its log lines.
void waitForAllWorkers(ros::NodeHandle& nh, const std::string& topic, int worker, int workers,
                       const std::string& label);

}  // namespace ssosil_sim
