#include "ros_glue/episode_bag_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace ssosil_sim {
namespace {

bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

rosbag::CompressionType parseCompression(const std::string& name) {
  if (name == "lz4") return rosbag::compression::LZ4;
  if (name == "bz2") return rosbag::compression::BZ2;
  if (name == "none") return rosbag::compression::Uncompressed;
  throw std::invalid_argument("unknown compression '" + name + "'");
}

}  // namespace

EpisodeBagWriter::EpisodeBagWriter(std::string out_dir, const std::string& compression)
    : out_dir_(std::move(out_dir)), compression_(parseCompression(compression)) {}

EpisodeBagWriter::~EpisodeBagWriter() {
  try {
    abort();
  } catch (...) {
    // Destructors must not throw; the partial file keeps its `.active` name at worst.
  }
}

void EpisodeBagWriter::open(const std::string& base_name) {
  abort();
  base_name_ = base_name;
  active_path_ = out_dir_ + "/" + base_name + ".bag.active";
  auto bag = std::make_unique<rosbag::Bag>();
  bag->setCompression(compression_);
  bag->open(active_path_, rosbag::bagmode::Write);
  bag_ = std::move(bag);
}

std::string EpisodeBagWriter::finalize() {
  if (!bag_) throw std::logic_error("EpisodeBagWriter::finalize without an open bag");
  bag_->close();
  bag_.reset();
  std::string final_path = out_dir_ + "/" + base_name_ + ".bag";
  for (int n = 1; fileExists(final_path); ++n)
    final_path = out_dir_ + "/" + base_name_ + "_dup" + std::to_string(n) + ".bag";
  if (std::rename(active_path_.c_str(), final_path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + active_path_ + " to " + final_path + ": " +
                             std::strerror(errno));
  active_path_.clear();
  return final_path;
}

void EpisodeBagWriter::abort() {
  if (!bag_) return;
  bag_->close();
  bag_.reset();
  std::remove(active_path_.c_str());
  active_path_.clear();
}

void appendIndexLine(const std::string& out_dir, const std::string& csv_header,
                     const std::string& line) {
  const std::string path = out_dir + "/index.csv";
  const bool is_new = !fileExists(path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  const std::string text = (is_new ? csv_header + "\n" : std::string()) + line + "\n";
  const ssize_t n = ::write(fd, text.data(), text.size());
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size()))
    throw std::runtime_error("short write to " + path);
}

}  // namespace ssosil_sim
