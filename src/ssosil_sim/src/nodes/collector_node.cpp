// collector_node: runs the episodes of a demo dataset (the collection core, collection.h):
// for every task and episode it resets the sim with a fresh seed and waits until the
// recorder has written the bag, running an episode the recorder dropped again (bounded), and
// publishes what it did on `collection_summary`. Episodes whose bag the recorder's directory
// already holds (a relaunch after a kill or a full disk) are skipped. As one of several
// parallel workers it runs its share of the episodes and then waits for the rest.
#include <optional>
#include <set>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/Reset.h>
#include <ssosil_msgs/reset_client.h>

#include "ros_glue/conversions.h"
#include "ros_glue/params.h"
#include "ros_glue/recorder_ready.h"
#include "ros_glue/worker_barrier.h"
#include "ssosil_sim/collection.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {

class CollectorNode : public CollectionPort {
 public:
  CollectorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh), options_(loadCollectorOptions(pnh)), reset_(nh) {
    if (options_.wait_for_recorder) {
      recorded_sub_ = nh.subscribe("episode_recorded", 100, &CollectorNode::onRecorded, this);
      dropped_sub_ = nh.subscribe("episode_dropped", 100, &CollectorNode::onDropped, this);
    } else {
      status_sub_ = nh.subscribe("status", 100, &CollectorNode::onStatus, this);
    }
    summary_pub_ = nh.advertise<ssosil_msgs::CollectionSummary>("collection_summary", 1, true);
  }

  // Returns the process exit code.
  int run() {
    if (!reset_.waitForService(30.0))
      throw ConfigError("no reset service at " + reset_.name() + " after 30 s");
    std::set<std::pair<int, std::uint32_t>> recorded;
    if (options_.wait_for_recorder)
      recorded = waitForRecorder(nh_, {&recorded_sub_, &dropped_sub_});
    int num_tasks = 0;  // sim_node sets it in its namespace before it offers `reset`
    if (!nh_.getParam("num_tasks", num_tasks) && options_.tasks == "all")
      throw ConfigError("~tasks is 'all' but " + nh_.resolveName("num_tasks") +
                        " is not set by sim_node");
    const CollectionPlan plan = planCollection(
        parseTaskList(options_.tasks, num_tasks), options_.episodes_per_task,
        static_cast<std::uint32_t>(options_.seed), options_.worker, options_.workers, recorded);
    const ros::WallTime start = ros::WallTime::now();
    const CollectionTally t =
        runCollection(plan, options_.max_attempts, options_.episode_timeout, *this);
    const ssosil_msgs::CollectionSummary s = toSummaryMsg(
        t, plan, options_.worker, options_.workers, (ros::WallTime::now() - start).toSec());
    ROS_INFO("collector: %s%s", workerLabel().c_str(),
             describeCollection(t, plan, s.seconds, options_.wait_for_recorder).c_str());
    for (const std::string& r : s.retried_episodes) ROS_WARN("collector: retried %s", r.c_str());
    for (const std::string& f : s.failed_episodes) ROS_ERROR("collector: lost %s", f.c_str());
    summary_pub_.publish(s);
    if (options_.workers > 1)
      waitForAllWorkers(nh_, options_.barrier, options_.worker, options_.workers,
                        "collector: " + workerLabel());
    const bool ok = s.failed == 0 && ros::ok();
    if (options_.stay_up) ros::spin();
    return ok ? 0 : 1;
  }

  AttemptOutcome attempt(const CollectionEpisode& e, double timeout_s) override {
    ssosil_msgs::Reset srv;
    srv.request.task_id = e.task;
    srv.request.seed = e.seed;
    outcome_ = std::nullopt;
    expected_ = e;
    std::string error;
    if (!reset_.call(srv, &error)) throw ConfigError(error);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && !outcome_ && ros::WallTime::now() < deadline) spinOnce(0.01);
    if (!ros::ok()) return {};
    if (!outcome_) return {AttemptOutcome::TIMED_OUT};
    return *outcome_;
  }
  void warn(const std::string& text) override { ROS_WARN("collector: %s", text.c_str()); }
  void taskDone(int task, std::uint32_t recorded) override {
    ROS_INFO("collector: task %d done (%u bags so far)", task, recorded);
  }

 private:
  static void spinOnce(double s) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(s));
  }

  std::string workerLabel() const {
    if (options_.workers == 1) return "";
    return "worker " + std::to_string(options_.worker) + "/" + std::to_string(options_.workers) +
           ": ";
  }

  bool expected(int task, std::uint32_t seed) const {
    return task == expected_.task && seed == expected_.seed;
  }
  void onRecorded(const ssosil_msgs::EpisodeInfo::ConstPtr& m) {
    if (expected(m->task_id, m->seed))
      outcome_ = AttemptOutcome{AttemptOutcome::RECORDED, m->success != 0, m->steps};
  }
  void onDropped(const ssosil_msgs::EpisodeInfo::ConstPtr& m) {
    if (expected(m->task_id, m->seed)) outcome_ = AttemptOutcome{AttemptOutcome::DROPPED};
  }
  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& m) {
    if (m->done && expected(m->task_id, m->seed))
      outcome_ = AttemptOutcome{AttemptOutcome::RECORDED, m->success != 0, m->step};
  }

  ros::NodeHandle nh_;
  CollectorOptions options_;
  ssosil_msgs::ResetClient reset_;
  ros::Subscriber recorded_sub_, dropped_sub_, status_sub_;
  ros::Publisher summary_pub_;
  CollectionEpisode expected_{-1, 0};
  std::optional<AttemptOutcome> outcome_;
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
