#include "ros_glue/recorder_ready.h"

#include <string>

#include <ros/callback_queue.h>
#include <ros/topic.h>
#include <ssosil_msgs/RecorderReady.h>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {

std::set<std::pair<int, std::uint32_t>> waitForRecorder(
    const ros::NodeHandle& nh, const std::vector<const ros::Subscriber*>& links) {
  ros::NodeHandle handle(nh);
  const auto ready = ros::topic::waitForMessage<ssosil_msgs::RecorderReady>(
      "recorder_ready", handle, ros::Duration(30.0));
  if (!ready)
    throw ConfigError("no recorder on " + nh.resolveName("recorder_ready") + " after 30 s");
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  auto linked = [&] {
    for (const ros::Subscriber* s : links)
      if (s->getNumPublishers() == 0) return false;
    return true;
  };
  while (ros::ok() && ros::WallTime::now() < deadline && !linked())
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  std::string env;
  nh.getParam("env", env);  // set by sim_node before it offers `reset`
  std::set<std::pair<int, std::uint32_t>> recorded;
  for (const auto& e : ready->recorded)
    if (e.env == env) recorded.insert({e.task_id, e.seed});
  if (!recorded.empty())
    ROS_INFO("collector: %s already holds %zu %s episodes; recording the missing ones",
             ready->out_dir.c_str(), recorded.size(), env.c_str());
  return recorded;
}

}  // namespace ssosil_sim
