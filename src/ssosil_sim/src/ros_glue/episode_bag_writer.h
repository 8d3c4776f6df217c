#pragma once

#include <memory>
#include <string>

#include <ros/message_traits.h>
#include <rosbag/bag.h>

namespace ssosil_sim {

// Writes one episode bag under a temporary name (`<name>.bag.active`) and renames it to
// `<name>.bag` only once it is complete, so nothing half-written ever carries a final name.
class EpisodeBagWriter {
 public:
  EpisodeBagWriter(std::string out_dir, const std::string& compression);
  ~EpisodeBagWriter();  // an episode still open is aborted

  // Starts a bag, creating the output directory first if needed; throws
  // rosbag::BagException or std::runtime_error if that fails. A bag already open is
  // aborted first.
  void open(const std::string& base_name);
  bool isOpen() const { return bag_ != nullptr; }
  const std::string& activePath() const { return active_path_; }

  template <class T>
  void write(const std::string& topic, const ros::Time& stamp, const T& msg) {
    bag_->write(topic, stamp, msg);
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
    bag_->write(topic, stamp, msg, header);
  }

  // Closes and renames the bag; returns the final path. A name already taken gets a
  // `_dup<N>` suffix rather than overwriting an earlier bag.
  std::string finalize();
  // Closes and deletes the partial bag.
  void abort();

 private:
  std::string out_dir_;
  rosbag::CompressionType compression_;
  std::unique_ptr<rosbag::Bag> bag_;
  std::string base_name_;
  std::string active_path_;
};

// Creates `dir` and its missing parents; throws std::runtime_error naming the one that fails.
void makeDirs(const std::string& dir);
// Why `dir` could not be created (its nearest existing ancestor is not a writable
// directory), or "" when it exists or could be; creates nothing.
std::string uncreatableDirReason(const std::string& dir);

// Appends one line to `<out_dir>/index.csv` (header written when the file is new) with a
// single write, so a kill never leaves a half line in the middle of the file.
void appendIndexLine(const std::string& out_dir, const std::string& csv_header,
                     const std::string& line);

}  // namespace ssosil_sim
