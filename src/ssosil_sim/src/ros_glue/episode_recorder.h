#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <sensor_msgs/Image.h>
#include <ssosil_demo_bag/bag_writer.h>
#include <ssosil_demo_bag/format.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>

#include "ros_glue/dataset_dir.h"

namespace ssosil_sim {

// Assembles the image, applied-action and status streams of the sim into one bag per
// episode. Messages of one observation share its stamp; an episode opens with the status of
// step 0 and is complete when, after the `done` status, it holds steps + 1 images and
// `steps` actions. Images and actions belong to the episode once a status of it with the
// same or a later stamp has arrived; until then (topics are not ordered against each other)
// they wait in a bounded queue. An episode holds one message per topic and observation: a
// message repeating the stamp of one already kept (a latched message delivered twice, a
// status re-published when the sim rejects an action) is not recorded again, so a bag never
// depends on how often a message reached the recorder.
//
// A bag depends only on the episode (env, task, seed, actor), not on what the sim ran before
// or how the topics interleaved: the complete episode is written at once, ordered by stamp
// (status, image, action of each observation), its clock starting at the format's
// EPISODE_START, each
// header.seq counting that topic's messages in the episode, the status' episode counter 1 and
// its rejected/clamped counts those of this episode. So serial and parallel collection of the
// same seeds give byte-identical bags.
class EpisodeRecorder {
 public:
  // Writing a bag or the index failed (a full disk): what was being written is removed,
  // earlier bags are untouched.
  struct WriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
  };

  struct Result {
    ssosil_msgs::EpisodeInfo info;
    std::string path;
  };

  // `source` (who acted: "expert", "teleop") goes into every episode info.
  EpisodeRecorder(const std::string& out_dir, const std::string& compression,
                  const std::string& source = "expert");

  // Each returns a finished episode when that message completed one; throws WriteError.
  std::optional<Result> addImage(const sensor_msgs::Image& msg);
  std::optional<Result> addAction(const ssosil_msgs::Action& msg);
  std::optional<Result> addStatus(const ssosil_msgs::EpisodeStatus& msg);

  struct Dropped {
    ssosil_msgs::EpisodeInfo info;  // env, task and seed of the dropped episode
    std::string reason;
  };
  // Drops an episode that ended but stayed incomplete for `timeout` seconds (steady clock).
  std::optional<Dropped> dropStale(double timeout);
  // Removes the partial bag of an episode in progress (shutdown, SIGINT).
  void abortOpenEpisode();
  bool recording() const { return writer_.isOpen(); }
  std::size_t episodesWritten() const { return episodes_written_; }
  // Messages not recorded because they repeated one of their observation.
  std::size_t repeatsDropped() const { return repeats_dropped_; }

 private:
  struct Pending {
    ros::Time stamp;
    std::shared_ptr<sensor_msgs::Image> image;
    std::shared_ptr<ssosil_msgs::Action> action;
  };
  // A message of the open episode, kept until the episode is complete.
  struct Kept {
    ros::Time stamp;
    std::size_t arrival;
    std::shared_ptr<ssosil_msgs::EpisodeStatus> status;
    std::shared_ptr<sensor_msgs::Image> image;
    std::shared_ptr<ssosil_msgs::Action> action;
    int rank() const { return status ? 0 : image ? 1 : 2; }
  };
  bool keep(Kept kept);  // false, keeping nothing, for a repeat of a kept observation
  void clearKept();
  void writeEpisode();  // the kept messages, canonical, into the open bag
  void open(const ssosil_msgs::EpisodeStatus& status);
  std::optional<Result> flushPending();  // writes what now belongs, keeps the rest
  std::optional<Result> tryFinalize();
  bool belongs(const ros::Time& stamp) const;

  std::string out_dir_;
  std::string source_;
  ssosil_demo_bag::BagWriter writer_;
  std::deque<Pending> pending_;
  ssosil_msgs::EpisodeInfo info_;
  std::vector<Kept> kept_;
  std::set<std::pair<ros::Time, int>> kept_keys_;  // (stamp, rank) of every kept message
  std::uint32_t rejected_at_start_ = 0;            // the sim's counts at step 0 of this episode
  std::uint32_t clamped_at_start_ = 0;
  std::uint64_t episode_ = 0;
  ros::Time start_stamp_;
  ros::Time end_stamp_;     // stamp of the final observation, once done
  ros::Time status_stamp_;  // stamp of the newest status of this episode
  ros::Time last_stamp_;
  std::uint32_t images_ = 0;
  std::uint32_t actions_ = 0;
  bool done_ = false;
  double done_wall_ = 0.0;
  std::size_t episodes_written_ = 0;
  std::size_t repeats_dropped_ = 0;
};

}  // namespace ssosil_sim
