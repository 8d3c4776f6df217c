#include "ros_glue/episode_recorder.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <tuple>

namespace ssosil_sim {
namespace {

constexpr std::size_t MAX_PENDING = 4096;

std::string episodeLabel(const ssosil_msgs::EpisodeInfo& info) {
  return info.env + " task " + std::to_string(info.task_id) + " seed " + std::to_string(info.seed);
}

double wallNow() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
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
  if (!keep({msg.header.stamp, 0, nullptr, std::make_shared<sensor_msgs::Image>(msg), nullptr}))
    return std::nullopt;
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
  if (!keep({msg.header.stamp, 0, nullptr, nullptr, std::make_shared<ssosil_msgs::Action>(msg)}))
    return std::nullopt;
  ++actions_;
  return tryFinalize();
}

std::optional<EpisodeRecorder::Result> EpisodeRecorder::addStatus(
    const ssosil_msgs::EpisodeStatus& msg) {
  if (msg.step == 0 && msg.episode != episode_) open(msg);
  if (!writer_.isOpen() || msg.episode != episode_ || msg.header.stamp < start_stamp_ ||
      (done_ && msg.header.stamp > end_stamp_))
    return std::nullopt;
  if (!keep({msg.header.stamp, 0, std::make_shared<ssosil_msgs::EpisodeStatus>(msg), nullptr,
             nullptr}))
    return std::nullopt;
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
  const std::string name = episodeBaseName(status.env, status.task_id, status.seed);
  try {
    writer_.open(name);
  } catch (const std::exception& e) {
    throw WriteError("cannot start " + name + ".bag: " + e.what());
  }
  episode_ = status.episode;
  start_stamp_ = status.header.stamp;
  last_stamp_ = status.header.stamp;
  status_stamp_ = status.header.stamp;
  images_ = actions_ = 0;
  clearKept();
  rejected_at_start_ = status.rejected_actions;
  clamped_at_start_ = status.clamped_actions;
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
  done_ = false;
  Result result;
  std::optional<DatasetIndex> index;
  try {
    writeEpisode();  // sets the info's content digest
    result.info = info_;
    index.emplace(out_dir_);  // locked from before the rename until the line is written
    result.path = writer_.finalize();
  } catch (const std::exception& e) {
    writer_.abort();
    clearKept();
    throw WriteError("cannot write the bag of " + episodeLabel(info_) + ": " + e.what() +
                     " (its partial bag was removed)");
  }
  const std::string file = result.path.substr(result.path.find_last_of('/') + 1);
  try {
    index->append(file, info_);
  } catch (const std::exception& e) {
    // The bag is complete; a recorder started on this directory again indexes it.
    throw WriteError(std::string(e.what()) + " (" + file + " is complete but not yet indexed)");
  }
  ++episodes_written_;
  return result;
}

bool EpisodeRecorder::keep(Kept kept) {
  if (!kept_keys_.insert({kept.stamp, kept.rank()}).second) {
    ++repeats_dropped_;
    return false;
  }
  kept.arrival = kept_.size();
  kept_.push_back(std::move(kept));
  return true;
}

void EpisodeRecorder::clearKept() {
  kept_.clear();
  kept_keys_.clear();
}

void EpisodeRecorder::writeEpisode() {
  std::stable_sort(kept_.begin(), kept_.end(), [](const Kept& a, const Kept& b) {
    return std::make_tuple(a.stamp, a.rank(), a.arrival) <
           std::make_tuple(b.stamp, b.rank(), b.arrival);
  });
  std::uintmax_t bytes = ros::serialization::serializationLength(info_) + 64;  // + digest
  for (const Kept& k : kept_) {
    if (k.status) bytes += ros::serialization::serializationLength(*k.status);
    if (k.image) bytes += ros::serialization::serializationLength(*k.image);
    if (k.action) bytes += ros::serialization::serializationLength(*k.action);
  }
  writer_.start(ssosil_demo_bag::BagWriter::sizeBound(bytes, kept_.size() + 1));
  std::uint32_t seq[3] = {0, 0, 0};
  for (Kept& k : kept_) {
    const ros::Time t = ssosil_demo_bag::EPISODE_START + (k.stamp - start_stamp_);
    if (k.status) {
      ssosil_msgs::EpisodeStatus& s = *k.status;
      s.header.stamp = t;
      s.header.seq = seq[0]++;
      s.episode = 1;
      s.rejected_actions -= rejected_at_start_;
      s.clamped_actions -= clamped_at_start_;
      writer_.writeStatus(t, s);
    } else if (k.image) {
      sensor_msgs::Image& im = *k.image;
      im.header.stamp = t;
      im.header.seq = seq[1]++;
      writer_.writeImage(t, im);
    } else {
      ssosil_msgs::Action& a = *k.action;
      a.header.stamp = t;
      a.header.seq = seq[2]++;
      writer_.writeAction(t, a);
    }
  }
  clearKept();
  writer_.writeInfo(ssosil_demo_bag::EPISODE_START + (last_stamp_ - start_stamp_), info_);
}

std::optional<EpisodeRecorder::Dropped> EpisodeRecorder::dropStale(double timeout) {
  if (!writer_.isOpen() || !done_ || wallNow() - done_wall_ < timeout) return std::nullopt;
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "episode %lu incomplete after %.1f s (%u/%u images, %u/%u "
                "actions): partial bag removed",
                static_cast<unsigned long>(episode_), timeout, images_, info_.steps + 1, actions_,
                info_.steps);
  writer_.abort();
  clearKept();
  done_ = false;
  return Dropped{info_, buf};
}

void EpisodeRecorder::abortOpenEpisode() {
  writer_.abort();
  clearKept();
}

}  // namespace ssosil_sim
