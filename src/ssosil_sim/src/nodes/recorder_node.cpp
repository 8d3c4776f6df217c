// recorder_node: writes one demo bag per episode of the sim (image, applied action,
// status, latched episode info) plus the dataset's index.csv. It announces each bag on
// `episode_recorded` and each episode it had to drop (incomplete) on `episode_dropped`.
// Started on a directory a killed recorder left, it first removes the partial bag and
// indexes a bag renamed but not yet indexed; `recorder_ready` lists the episodes present, so
// a relaunched collection records only the missing ones. A bag it cannot write (a full
// disk) stops it with exit code 1, the earlier bags intact.
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/RecorderReady.h>

#include "ros_glue/dataset_dir.h"
#include "ros_glue/episode_recorder.h"
#include "ros_glue/params.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {

class RecorderNode {
 public:
  RecorderNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : options_(loadRecorderOptions(pnh)) {
    // The directory itself is made with the first bag, so a launch that another node
    // refuses (bad episodes_per_task, unknown task) leaves nothing behind.
    const std::string why = uncreatableDirReason(options_.out_dir);
    if (!why.empty()) throw ConfigError("~out_dir: cannot create " + options_.out_dir + ": " + why);
    recover();
    recorder_ =
        std::make_unique<EpisodeRecorder>(options_.out_dir, options_.compression, options_.source);
    recorded_pub_ = nh.advertise<ssosil_msgs::EpisodeInfo>("episode_recorded", 100);
    // A collector records a dropped episode again at once instead of waiting it out.
    dropped_pub_ = nh.advertise<ssosil_msgs::EpisodeInfo>("episode_dropped", 100);
    ready_pub_ = nh.advertise<ssosil_msgs::RecorderReady>("recorder_ready", 1, true);
    const auto hints = ros::TransportHints().tcpNoDelay();
    image_sub_ = nh.subscribe("image", 1000, &RecorderNode::onImage, this, hints);
    action_sub_ = nh.subscribe("action_applied", 1000, &RecorderNode::onAction, this, hints);
    status_sub_ = nh.subscribe("status", 1000, &RecorderNode::onStatus, this, hints);
    timer_ = nh.createWallTimer(ros::WallDuration(0.05), &RecorderNode::onTimer, this);
    ROS_INFO("recorder_node: writing demo bags (%s) to %s", options_.compression.c_str(),
             options_.out_dir.c_str());
  }

  ~RecorderNode() {
    if (recorder_ && recorder_->recording())
      ROS_WARN("recorder_node: shutting down mid-episode, partial bag removed");
    if (recorder_) recorder_->abortOpenEpisode();
  }

  bool failed() const { return failed_; }

 private:
  void recover() {
    const DirRecovery r = recoverDatasetDir(options_.out_dir);
    for (const std::string& name : r.removed)
      ROS_WARN("recorder_node: removed %s, the partial bag of a recorder that was stopped",
               name.c_str());
    for (const std::string& name : r.indexed)
      ROS_WARN("recorder_node: %s was complete but missing from index.csv: indexed", name.c_str());
    ready_.out_dir = options_.out_dir;
    ready_.recorded = r.recorded;
    if (!r.recorded.empty())
      ROS_INFO("recorder_node: %s already holds %zu episode bags", options_.out_dir.c_str(),
               r.recorded.size());
  }

  template <class Msg>
  void handle(const Msg& msg) {
    const std::size_t repeats = recorder_->repeatsDropped();
    try {
      std::optional<EpisodeRecorder::Result> done;
      if constexpr (std::is_same_v<Msg, sensor_msgs::Image>) done = recorder_->addImage(msg);
      if constexpr (std::is_same_v<Msg, ssosil_msgs::Action>) done = recorder_->addAction(msg);
      if constexpr (std::is_same_v<Msg, ssosil_msgs::EpisodeStatus>)
        done = recorder_->addStatus(msg);
      if (done) {
        ROS_DEBUG("recorded %s", done->path.c_str());
        recorded_pub_.publish(done->info);
      }
    } catch (const EpisodeRecorder::WriteError& e) {
      // Not retried: every later bag would fail the same way while the collector moves on.
      ROS_FATAL(
          "recorder_node: %s. The bags written before (%zu by this recorder) are complete and "
          "in %s/index.csv. Free space and relaunch the same command: it records only the "
          "missing episodes.",
          e.what(), recorder_->episodesWritten(), options_.out_dir.c_str());
      failed_ = true;
      ros::shutdown();
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(1.0, "recorder_node: %s", e.what());
    }
    if (recorder_->repeatsDropped() != repeats)
      ROS_INFO(
          "recorder_node: a repeated message of stamp %.3f not recorded again (%zu repeated "
          "messages so far)",
          msg.header.stamp.toSec(), recorder_->repeatsDropped());
  }

  void onImage(const sensor_msgs::Image::ConstPtr& msg) { handle(*msg); }
  void onAction(const ssosil_msgs::Action::ConstPtr& msg) { handle(*msg); }
  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& msg) { handle(*msg); }

  void onTimer(const ros::WallTimerEvent&) {
    // Collectors wait for this before the first reset, so no episode starts unrecorded.
    if (!ready_sent_ && image_sub_.getNumPublishers() > 0 && action_sub_.getNumPublishers() > 0 &&
        status_sub_.getNumPublishers() > 0) {
      ready_pub_.publish(ready_);
      ready_sent_ = true;
    }
    if (const auto dropped = recorder_->dropStale(options_.finalize_timeout)) {
      ROS_ERROR("recorder_node: %s", dropped->reason.c_str());
      dropped_pub_.publish(dropped->info);
    }
  }

  RecorderOptions options_;
  std::unique_ptr<EpisodeRecorder> recorder_;
  ros::Publisher recorded_pub_, dropped_pub_, ready_pub_;
  ssosil_msgs::RecorderReady ready_;
  bool ready_sent_ = false;
  bool failed_ = false;
  ros::Subscriber image_sub_, action_sub_, status_sub_;
  ros::WallTimer timer_;
};

}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "recorder_node");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    // Destroyed when ros::spin returns after SIGINT, which removes a partial bag.
    ssosil_sim::RecorderNode node(nh, pnh);
    ros::spin();
    if (node.failed()) return 1;
  } catch (const std::exception& e) {
    ROS_FATAL("recorder_node: %s", e.what());
    return 1;
  }
  return 0;
}
