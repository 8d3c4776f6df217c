#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include <ros/message_traits.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>

#include "ssosil_demo_bag/episode_digest.h"
#include "ssosil_demo_bag/episode_info.h"

namespace ssosil_demo_bag {

// Writes one episode bag (format.h) under a temporary name (`<name>.bag.active`, locked while
// open so that a recovering recorder leaves it alone) and renames it to `<name>.bag` only
// once it is complete, so nothing half-written ever carries a final name. The whole bag is
// written at once, into disk space reserved first: rosbag cannot take back a chunk it failed
// to write (its close, also in its destructor, would throw again), so a full disk must fail
// before.
//
// Use: open(), start(bytes), the episode's messages in bag-time order (writeStatus,
// writeImage, writeAction per observation), writeInfo() last, finalize().
class BagWriter {
 public:
  // `compression`: "lz4", "bz2" or "none"; throws std::invalid_argument otherwise.
  BagWriter(std::string out_dir, const std::string& compression);
  ~BagWriter();  // an episode still open is aborted
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // Creates the bag's `.active` file (and the output directory if needed); throws
  // std::runtime_error if that fails. A bag already open is aborted first.
  void open(const std::string& base_name);
  bool isOpen() const { return lock_fd_ >= 0; }
  const std::string& activePath() const { return active_path_; }

  // Reserves `bytes` for the bag (an upper bound of what the writes below take) and starts
  // rosbag's file; throws std::runtime_error (e.g. "No space left on device").
  void start(std::uintmax_t bytes);
  // What a bag of these message sizes (serialized, in bytes) takes at most on disk.
  static std::uintmax_t sizeBound(std::uintmax_t message_bytes, std::size_t messages);

  // The episode's messages, stamped with their bag time. Images and actions enter the
  // content digest. Each throws std::runtime_error naming the cause of a failed write.
  void writeStatus(const ros::Time& t, const ssosil_msgs::EpisodeStatus& status);
  void writeImage(const ros::Time& t, const sensor_msgs::Image& image);
  void writeAction(const ros::Time& t, const ssosil_msgs::Action& action);
  // Last: the episode info, latched, its content_digest set to what was written (the current
  // schema; an earlier schema has no digest and writes the fields it had).
  void writeInfo(const ros::Time& t, ssosil_msgs::EpisodeInfo& info,
                 InfoSchema schema = InfoSchema::CURRENT);
  // Any other message, outside the format (tests write bags other recorders would).
  template <class T>
  void write(const std::string& topic, const ros::Time& t, const T& msg) {
    if (!bag_) throw std::logic_error("BagWriter::write before start");
    try {
      bag_->write(topic, t, msg);
    } catch (const rosbag::BagIOException& e) {
      throwWithCause(e, errno);
    }
  }

  // Closes and renames the bag; returns the final path. A name already taken gets a
  // `_dup<N>` suffix rather than overwriting an earlier bag. If closing fails, the partial
  // bag is deleted and the error thrown.
  std::string finalize();
  // Closes and deletes the partial bag; never throws.
  void abort();

 private:
  // rosbag's I/O errors do not say why; errno, still that of the failed write, does.
  [[noreturn]] static void throwWithCause(const rosbag::BagIOException& e, int err);
  [[noreturn]] void abortAndThrow(const rosbag::BagIOException& e);
  void removeActive();
  std::string out_dir_;
  rosbag::CompressionType compression_;
  std::unique_ptr<rosbag::Bag> bag_;
  std::string base_name_;
  std::string active_path_;
  int lock_fd_ = -1;  // holds the `.active` file's flock
  EpisodeDigest digest_;
};

}  // namespace ssosil_demo_bag
