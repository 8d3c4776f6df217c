#include "ros_glue/episode_recorder.h"

#include <chrono>
#include <cstdio>

namespace ssosil_sim {
namespace {

constexpr std::size_t MAX_PENDING = 4096;
const char* INDEX_HEADER = "file,env,task_id,task_name,seed,success,steps,image_width,image_height";

double wallNow() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// rosbag refuses stamps below ros::TIME_MIN.
ros::Time bagStamp(const ros::Time& t) { return t < ros::TIME_MIN ? ros::TIME_MIN : t; }

std::string baseName(const ssosil_msgs::EpisodeStatus& s) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%s_task%02d_seed%06u", s.env.c_str(), s.task_id, s.seed);
  return buf;
}

}  // namespace

EpisodeRecorder::EpisodeRecorder(const std::string& out_dir, const std::string& compression,
                                 const std::string& source)
    : out_dir_(out_dir), source_(source), writer_(out_dir, compression) {}

bool EpisodeRecorder::belongs(const ros::Time& stamp) const {
  // Only up to the newest status of this episode: the sim publishes an observation's image
  // before its status, so a later stamp may still be the first image of a next episode (a
  // reset mid-episode). Once done, later stamps belong to the next episode.
  return writer_.isOpen() && stamp >= start_stamp_ && stamp <= status_stamp_;
}

std::optional<EpisodeRecorder::Result> EpisodeRecorder::addImage(const sensor_msgs::Image& msg) {
  if (!belongs(msg.header.stamp)) {
    if (pending_.size() >= MAX_PENDING) pending_.pop_front();
    pending_.push_back({msg.header.stamp, std::make_shared<sensor_msgs::Image>(msg), nullptr});
    return std::nullopt;
  }
  writer_.write(demo_bag::IMAGE_TOPIC, bagStamp(msg.header.stamp), msg);
  digest_.addImage(bagStamp(msg.header.stamp).toNSec(), msg.width, msg.height, msg.data.data(),
                   msg.data.size());
  if (msg.width != info_.image_width || msg.height != info_.image_height) {
    info_.image_width = msg.width;
    info_.image_height = msg.height;
  }
  ++images_;
  last_stamp_ = std::max(last_stamp_, msg.header.stamp);
  return tryFinalize();
}

std::optional<EpisodeRecorder::Result> EpisodeRecorder::addAction(const ssosil_msgs::Action& msg) {
  if (!belongs(msg.header.stamp)) {
    if (pending_.size() >= MAX_PENDING) pending_.pop_front();
    pending_.push_back({msg.header.stamp, nullptr, std::make_shared<ssosil_msgs::Action>(msg)});
    return std::nullopt;
  }
  writer_.write(demo_bag::ACTION_TOPIC, bagStamp(msg.header.stamp), msg);
  digest_.addAction(bagStamp(msg.header.stamp).toNSec(), msg);
  ++actions_;
  return tryFinalize();
}

std::optional<EpisodeRecorder::Result> EpisodeRecorder::addStatus(
    const ssosil_msgs::EpisodeStatus& msg) {
  if (msg.step == 0 && msg.episode != episode_) open(msg);
  if (!writer_.isOpen() || msg.episode != episode_ || msg.header.stamp < start_stamp_ ||
      (done_ && msg.header.stamp > end_stamp_))
    return std::nullopt;
  writer_.write(demo_bag::STATUS_TOPIC, bagStamp(msg.header.stamp), msg);
  last_stamp_ = std::max(last_stamp_, msg.header.stamp);
  status_stamp_ = std::max(status_stamp_, msg.header.stamp);
  if (msg.done && !done_) {
    done_ = true;
    end_stamp_ = msg.header.stamp;
    done_wall_ = wallNow();
    info_.steps = msg.step;
    info_.success = msg.success;
  }
  // Messages that waited for this status.
  if (std::optional<Result> result = flushPending()) return result;
  return tryFinalize();
}

void EpisodeRecorder::open(const ssosil_msgs::EpisodeStatus& status) {
  // A reset in the middle of an episode leaves it incomplete: it is not a demo.
  writer_.abort();
  writer_.open(baseName(status));
  episode_ = status.episode;
  start_stamp_ = status.header.stamp;
  last_stamp_ = status.header.stamp;
  status_stamp_ = status.header.stamp;
  images_ = actions_ = 0;
  digest_ = ssosil_msgs::EpisodeDigest();
  done_ = false;
  info_ = ssosil_msgs::EpisodeInfo();
  info_.env = status.env;
  info_.task_id = status.task_id;
  info_.task_name = status.task_name;
  info_.seed = status.seed;
  info_.source = source_;
  info_.max_steps = status.max_steps;
  info_.success_hold_steps = status.success_hold_steps;
  flushPending();  // cannot complete the episode: it is not done yet
}

std::optional<EpisodeRecorder::Result> EpisodeRecorder::flushPending() {
  std::deque<Pending> pending;
  pending.swap(pending_);
  std::optional<Result> result;
  for (const Pending& p : pending) {
    if (writer_.isOpen() && p.stamp < start_stamp_) continue;  // left over from an earlier episode
    // Whatever does not belong (yet) goes back to pending_.
    std::optional<Result> r = p.image ? addImage(*p.image) : addAction(*p.action);
    if (r) result = std::move(r);
  }
  return result;
}

std::optional<EpisodeRecorder::Result> EpisodeRecorder::tryFinalize() {
  if (!done_ || images_ != info_.steps + 1 || actions_ != info_.steps) return std::nullopt;
  info_.content_digest = digest_.text();
  writer_.writeLatched(demo_bag::EPISODE_INFO_TOPIC, bagStamp(last_stamp_), info_);
  Result result;
  result.info = info_;
  result.path = writer_.finalize();
  const std::string file = result.path.substr(result.path.find_last_of('/') + 1);
  char line[512];
  std::snprintf(line, sizeof(line), "%s,%s,%d,\"%s\",%u,%d,%u,%u,%u", file.c_str(),
                info_.env.c_str(), info_.task_id, info_.task_name.c_str(), info_.seed,
                info_.success ? 1 : 0, info_.steps, info_.image_width, info_.image_height);
  appendIndexLine(out_dir_, INDEX_HEADER, line);
  done_ = false;
  ++episodes_written_;
  return result;
}

std::string EpisodeRecorder::dropStale(double timeout) {
  if (!writer_.isOpen() || !done_ || wallNow() - done_wall_ < timeout) return "";
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "episode %lu incomplete after %.1f s (%u/%u images, %u/%u "
                "actions): partial bag removed",
                static_cast<unsigned long>(episode_), timeout, images_, info_.steps + 1, actions_,
                info_.steps);
  writer_.abort();
  done_ = false;
  return buf;
}

void EpisodeRecorder::abortOpenEpisode() { writer_.abort(); }

}  // namespace ssosil_sim
