#include "ros_glue/episode_bag_writer.h"

#include <fcntl.h>
#include <sys/file.h>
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

void makeDirs(const std::string& dir) {
  for (std::size_t i = 1; i <= dir.size(); ++i) {
    if (i < dir.size() && dir[i] != '/') continue;
    const std::string path = dir.substr(0, i);
    if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
      throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  }
}

std::string uncreatableDirReason(const std::string& dir) {
  std::string path = dir;
  while (!path.empty() && !fileExists(path)) {
    const std::size_t slash = path.find_last_of('/');
    path = slash == std::string::npos ? std::string() : path.substr(0, slash);
  }
  if (path.empty()) path = (!dir.empty() && dir[0] == '/') ? "/" : ".";
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return path + " is not a directory";
  if (::access(path.c_str(), W_OK | X_OK) != 0) return path + " is not writable";
  return std::string();
}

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
  makeDirs(out_dir_);  // here, not at construction: a refused launch leaves no directory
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
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  // Recorders of parallel collection workers share the index: the lock makes "empty, so
  // write the header first" one step.
  if (::flock(fd, LOCK_EX) != 0) {
    const int err = errno;
    ::close(fd);
    throw std::runtime_error("cannot lock " + path + ": " + std::strerror(err));
  }
  struct stat st {};
  const bool is_new = ::fstat(fd, &st) == 0 && st.st_size == 0;
  const std::string text = (is_new ? csv_header + "\n" : std::string()) + line + "\n";
  const ssize_t n = ::write(fd, text.data(), text.size());
  ::close(fd);  // releases the lock
  if (n != static_cast<ssize_t>(text.size())) throw std::runtime_error("short write to " + path);
}

}  // namespace ssosil_sim
