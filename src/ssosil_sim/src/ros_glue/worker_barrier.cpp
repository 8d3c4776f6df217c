#include "ros_glue/worker_barrier.h"

#include <set>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/UInt32.h>

namespace ssosil_sim {

void waitForAllWorkers(ros::NodeHandle& nh, const std::string& topic, int worker, int workers,
                       const std::string& label) {
  std::set<std::uint32_t> done;
  const boost::function<void(const std_msgs::UInt32::ConstPtr&)> on_done =
      [&done](const std_msgs::UInt32::ConstPtr& m) { done.insert(m->data); };
  ros::Subscriber sub = nh.subscribe<std_msgs::UInt32>(topic, workers, on_done);
  ros::Publisher pub = nh.advertise<std_msgs::UInt32>(topic, 1, true);
  std_msgs::UInt32 me;
  me.data = static_cast<std::uint32_t>(worker);
  pub.publish(me);
  const ros::WallTime start = ros::WallTime::now();
  while (ros::ok() && static_cast<int>(done.size()) < workers) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
    ROS_INFO_THROTTLE(30.0, "%swaiting for %d other workers (%.0f s)", label.c_str(),
                      workers - static_cast<int>(done.size()),
                      (ros::WallTime::now() - start).toSec());
  }
  // Stay a moment, so the workers still connecting get this one's latched message.
  ros::WallDuration(0.5).sleep();
}

}  // namespace ssosil_sim
