#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <ros/message_traits.h>
#include <rosbag/bag.h>

namespace ssosil_sim {

// Writes one episode bag under a temporary name (`<name>.bag.active`, locked while open so
// that recoverDatasetDir leaves it alone) and renames it to `<name>.bag` only once it is
// complete, so nothing half-written ever carries a final name. The whole bag is written at
// once, into disk space reserved first: rosbag cannot take back a chunk it failed to write
// (its close, also in its destructor, would throw again), so a full disk must fail before.
class EpisodeBagWriter {
 public:
  EpisodeBagWriter(std::string out_dir, const std::string& compression);
  ~EpisodeBagWriter();  // an episode still open is aborted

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

  template <class T>
  void write(const std::string& topic, const ros::Time& stamp, const T& msg) {
    try {
      bag_->write(topic, stamp, msg);
    } catch (const rosbag::BagIOException& e) {
      throwWithCause(e, errno);
    }
  }

  // Writes `msg` with a latched connection header, so `rosbag play` latches it.
  template <class T>
  void writeLatched(const std::string& topic, const ros::Time& stamp, const T& msg) {
    auto header = boost::make_shared<ros::M_string>();
    (*header)["type"] = ros::message_traits::datatype(msg);
    (*header)["md5sum"] = ros::message_traits::md5sum(msg);
    (*header)["message_definition"] = ros::message_traits::definition(msg);
    (*header)["callerid"] = "/ssosil_recorder";
    (*header)["latching"] = "1";
    try {
      bag_->write(topic, stamp, msg, header);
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
};

}  // namespace ssosil_sim
