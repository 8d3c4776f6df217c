// collector_node: runs the episodes of a demo dataset: for every task and episode it
// resets the sim with a fresh seed and waits until the recorder has written the bag, running
// an episode the recorder dropped again (bounded), and publishes what it did on
// `collection_summary`. Episodes whose bag the recorder's directory already holds (a
// relaunch after a kill or a full disk) are skipped, so a relaunch records only the missing
// ones. As one of several parallel workers it runs its share of the episodes
// and then waits for the rest.
#include <cstdio>
#include <set>
#include <sstream>
#include <vector>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <ros/topic.h>
#include <ssosil_msgs/CollectionSummary.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/RecorderReady.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/reset_client.h>
#include <std_msgs/UInt32.h>

#include "ros_glue/params.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {

class CollectorNode {
 public:
  CollectorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh), options_(loadCollectorOptions(pnh)) {
    if (options_.wait_for_recorder) {
      recorded_sub_ = nh.subscribe("episode_recorded", 100, &CollectorNode::onRecorded, this);
      dropped_sub_ = nh.subscribe("episode_dropped", 100, &CollectorNode::onDropped, this);
    } else {
      status_sub_ = nh.subscribe("status", 100, &CollectorNode::onStatus, this);
    }
    summary_pub_ = nh.advertise<ssosil_msgs::CollectionSummary>("collection_summary", 1, true);
    reset_ = ssosil_msgs::ResetClient(nh);
  }

  // Returns the process exit code.
  int run() {
    if (!reset_.waitForService(30.0))
      throw ConfigError("no reset service at " + reset_.name() + " after 30 s");
    if (options_.wait_for_recorder) {
      const auto ready = ros::topic::waitForMessage<ssosil_msgs::RecorderReady>(
          "recorder_ready", nh_, ros::Duration(30.0));
      if (!ready)
        throw ConfigError("no recorder on " + nh_.resolveName("recorder_ready") + " after 30 s");
      noteRecorded(*ready);
      // The recorder is ready once it hears the sim; its answers reach this node only once
      // these links are up (under load they can come after recorder_ready, and a lost
      // episode_recorded means a retry that writes the episode twice).
      const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
      while (ros::ok() && ros::WallTime::now() < deadline &&
             (recorded_sub_.getNumPublishers() == 0 || dropped_sub_.getNumPublishers() == 0))
        ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    }
    const std::vector<int> tasks = parseTasks();
    summary_.worker = static_cast<std::uint32_t>(options_.worker);
    summary_.workers = static_cast<std::uint32_t>(options_.workers);
    int seed = options_.seed;
    const ros::WallTime start = ros::WallTime::now();
    for (int task : tasks) {
      for (int e = 0; e < options_.episodes_per_task && ros::ok(); ++e, ++seed) {
        // The serial run's episode index is seed - options_.seed.
        if ((seed - options_.seed) % options_.workers != options_.worker) continue;
        if (recorded_before_.count({task, static_cast<std::uint32_t>(seed)})) {
          ++summary_.already_recorded;
          continue;
        }
        runEpisode(task, static_cast<std::uint32_t>(seed));
      }
      ROS_INFO("collector: task %d done (%u bags so far)", task, summary_.recorded);
    }
    summary_.seconds = (ros::WallTime::now() - start).toSec();
    ROS_INFO(
        "collector: %s%u episodes %s (%u successful demos), %u already recorded, %u retried, "
        "%u failed, %lu steps, %.2f s, %.1f episodes/s, %.0f steps/s",
        workerLabel().c_str(), summary_.recorded, options_.wait_for_recorder ? "recorded" : "run",
        summary_.expert_successes, summary_.already_recorded, summary_.retried, summary_.failed,
        static_cast<unsigned long>(summary_.steps), summary_.seconds,
        summary_.recorded / summary_.seconds, summary_.steps / summary_.seconds);
    for (const std::string& r : summary_.retried_episodes)
      ROS_WARN("collector: retried %s", r.c_str());
    for (const std::string& f : summary_.failed_episodes)
      ROS_ERROR("collector: lost %s", f.c_str());
    summary_pub_.publish(summary_);
    if (options_.workers > 1) waitForAllWorkers();
    const bool ok = summary_.failed == 0 && ros::ok();
    if (options_.stay_up) ros::spin();
    return ok ? 0 : 1;
  }

 private:
  // Runs one episode until its bag is written, at most options_.max_attempts times: an
  // attempt the recorder dropped or that timed out is reset again with the same task and
  // seed, which gives the same demo.
  void runEpisode(int task, std::uint32_t seed) {
    std::string why;
    for (int attempt = 1; attempt <= options_.max_attempts && ros::ok(); ++attempt) {
      ssosil_msgs::Reset srv;
      srv.request.task_id = task;
      srv.request.seed = seed;
      recorded_ = dropped_ = false;
      expected_task_ = task;
      expected_seed_ = seed;
      std::string reset_error;
      if (!reset_.call(srv, &reset_error)) throw ConfigError(reset_error);
      const ros::WallTime deadline =
          ros::WallTime::now() + ros::WallDuration(options_.episode_timeout);
      while (ros::ok() && !recorded_ && !dropped_ && ros::WallTime::now() < deadline)
        ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
      if (recorded_) {
        ++summary_.recorded;
        summary_.expert_successes += last_.success ? 1 : 0;
        summary_.steps += last_.steps;
        if (attempt > 1) {
          ++summary_.retried;
          summary_.retried_episodes.push_back(episodeLabel(task, seed) + ": " +
                                              std::to_string(attempt) + " attempts (" + why + ")");
        }
        return;
      }
      if (!ros::ok()) return;
      char timeout[64];
      std::snprintf(timeout, sizeof(timeout), "not recorded within %.0f s",
                    options_.episode_timeout);
      why = dropped_ ? "the recorder dropped it incomplete" : timeout;
      ROS_WARN("collector: %s attempt %d of %d: %s", episodeLabel(task, seed).c_str(), attempt,
               options_.max_attempts, why.c_str());
    }
    if (!ros::ok()) return;
    ++summary_.failed;
    summary_.failed_episodes.push_back(episodeLabel(task, seed) + ": " + why + ", " +
                                       std::to_string(options_.max_attempts) + " attempts");
  }

  // The episodes of this env whose bags the recorder found in its directory at start.
  void noteRecorded(const ssosil_msgs::RecorderReady& ready) {
    std::string env;
    nh_.getParam("env", env);  // set by sim_node before it offers `reset`
    for (const ssosil_msgs::EpisodeInfo& e : ready.recorded)
      if (e.env == env) recorded_before_.insert({e.task_id, e.seed});
    if (!recorded_before_.empty())
      ROS_INFO("collector: %s already holds %zu %s episodes; recording the missing ones",
               ready.out_dir.c_str(), recorded_before_.size(), env.c_str());
  }

  static std::string episodeLabel(int task, std::uint32_t seed) {
    return "task " + std::to_string(task) + " seed " + std::to_string(seed);
  }

  std::vector<int> parseTasks() const {
    std::vector<int> tasks;
    if (options_.tasks == "all") {
      // sim_node sets `num_tasks` in its namespace before it offers `reset`.
      int num_tasks = 0;
      if (!nh_.getParam("num_tasks", num_tasks) || num_tasks <= 0)
        throw ConfigError("~tasks is 'all' but " + nh_.resolveName("num_tasks") +
                          " is not set by sim_node");
      for (int t = 0; t < num_tasks; ++t) tasks.push_back(t);
      return tasks;
    }
    std::stringstream ss(options_.tasks);
    std::string item;
    while (std::getline(ss, item, ',')) {
      try {
        tasks.push_back(std::stoi(item));
      } catch (const std::exception&) {
        throw ConfigError("~tasks: '" + item + "' is not a task id");
      }
    }
    return tasks;
  }

  std::string workerLabel() const {
    if (options_.workers == 1) return "";
    return "worker " + std::to_string(options_.worker) + "/" + std::to_string(options_.workers) +
           ": ";
  }

  // The launch ends when a required node exits: a worker that is done waits until every
  // worker has announced itself on the barrier (latched, one message per worker).
  void waitForAllWorkers() {
    std::set<std::uint32_t> done;
    const boost::function<void(const std_msgs::UInt32::ConstPtr&)> on_done =
        [&done](const std_msgs::UInt32::ConstPtr& m) { done.insert(m->data); };
    ros::Subscriber sub =
        nh_.subscribe<std_msgs::UInt32>(options_.barrier, options_.workers, on_done);
    ros::Publisher pub = nh_.advertise<std_msgs::UInt32>(options_.barrier, 1, true);
    std_msgs::UInt32 me;
    me.data = static_cast<std::uint32_t>(options_.worker);
    pub.publish(me);
    const ros::WallTime start = ros::WallTime::now();
    while (ros::ok() && static_cast<int>(done.size()) < options_.workers) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
      ROS_INFO_THROTTLE(30.0, "collector: %swaiting for %d other workers (%.0f s)",
                        workerLabel().c_str(), options_.workers - static_cast<int>(done.size()),
                        (ros::WallTime::now() - start).toSec());
    }
    // Stay a moment, so the workers still connecting get this one's latched message.
    ros::WallDuration(0.5).sleep();
  }

  void onRecorded(const ssosil_msgs::EpisodeInfo::ConstPtr& msg) {
    if (msg->task_id != expected_task_ || msg->seed != expected_seed_) return;
    last_ = *msg;
    recorded_ = true;
  }

  void onDropped(const ssosil_msgs::EpisodeInfo::ConstPtr& msg) {
    if (msg->task_id == expected_task_ && msg->seed == expected_seed_) dropped_ = true;
  }

  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& msg) {
    if (!msg->done || msg->task_id != expected_task_ || msg->seed != expected_seed_) return;
    last_.success = msg->success;
    last_.steps = msg->step;
    recorded_ = true;
  }

  ros::NodeHandle nh_;
  CollectorOptions options_;
  ros::Subscriber recorded_sub_, dropped_sub_, status_sub_;
  ros::Publisher summary_pub_;
  ssosil_msgs::CollectionSummary summary_;
  int expected_task_ = -1;
  std::uint32_t expected_seed_ = 0;
  ssosil_msgs::ResetClient reset_;
  std::set<std::pair<int, std::uint32_t>> recorded_before_;  // (task, seed)
  bool recorded_ = false;
  bool dropped_ = false;
  ssosil_msgs::EpisodeInfo last_;
};

}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "collector_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    ssosil_sim::CollectorNode node(nh, pnh);
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("collector_node: %s", e.what());
    return 1;
  }
}
