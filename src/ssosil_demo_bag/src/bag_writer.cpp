#include "ssosil_demo_bag/bag_writer.h"

#include <dirent.h>
#include <fcntl.h>
#include <linux/falloc.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "ssosil_demo_bag/format.h"

namespace ssosil_demo_bag {
namespace {

namespace fs = std::filesystem;

bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// Points the descriptors open on `path` (but `keep_fd`) at /dev/null, so that a deleted
// file's space is freed although a rosbag::Bag that could not be closed still holds it.
void detachFromDisk(const std::string& path, int keep_fd) {
  const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null_fd < 0) return;
  DIR* fds = ::opendir("/proc/self/fd");
  if (fds) {
    char target[PATH_MAX];
    while (const dirent* e = ::readdir(fds)) {
      const int fd = std::atoi(e->d_name);
      if (fd <= 2 || fd == keep_fd || fd == null_fd || fd == ::dirfd(fds)) continue;
      const std::string link = std::string("/proc/self/fd/") + e->d_name;
      const ssize_t n = ::readlink(link.c_str(), target, sizeof(target) - 1);
      if (n > 0 && std::string(target, static_cast<std::size_t>(n)) == path) ::dup2(null_fd, fd);
    }
    ::closedir(fds);
  }
  ::close(null_fd);
}

rosbag::CompressionType parseCompression(const std::string& name) {
  if (name == "lz4") return rosbag::compression::LZ4;
  if (name == "bz2") return rosbag::compression::BZ2;
  if (name == "none") return rosbag::compression::Uncompressed;
  throw std::invalid_argument("unknown compression '" + name + "'");
}

}  // namespace

BagWriter::BagWriter(std::string out_dir, const std::string& compression)
    : out_dir_(std::move(out_dir)), compression_(parseCompression(compression)) {}

BagWriter::~BagWriter() { abort(); }

void BagWriter::open(const std::string& base_name) {
  abort();
  // Here, not at construction: a refused launch leaves no directory.
  std::error_code ec;
  fs::create_directories(out_dir_, ec);
  if (ec) throw std::runtime_error("cannot create " + out_dir_ + ": " + ec.message());
  digest_ = EpisodeDigest();
  base_name_ = base_name;
  active_path_ = out_dir_ + "/" + base_name + ".bag.active";
  // Created and locked before rosbag writes into it, so no recovering recorder takes it for
  // a killed one's.
  lock_fd_ = ::open(active_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) {
    const int err = errno;
    active_path_.clear();
    throw std::runtime_error("cannot create " + out_dir_ + "/" + base_name +
                             ".bag.active: " + std::strerror(err));
  }
  ::flock(lock_fd_, LOCK_EX);
}

std::uintmax_t BagWriter::sizeBound(std::uintmax_t message_bytes, std::size_t messages) {
  // Messages twice over (an LZ4 or BZ2 chunk never doubles its input), a record header and
  // index entry per message, and the file header, connection and chunk records.
  return 2 * message_bytes + 128 * static_cast<std::uintmax_t>(messages) + 64 * 1024;
}

void BagWriter::start(std::uintmax_t bytes) {
  if (lock_fd_ < 0) throw std::logic_error("BagWriter::start without open");
  // KEEP_SIZE: rosbag truncates the file when it opens it; the blocks stay reserved.
  const int err = ::fallocate(lock_fd_, FALLOC_FL_KEEP_SIZE, 0, static_cast<off_t>(bytes));
  if (err != 0 && errno != EOPNOTSUPP) {
    const std::string why = std::strerror(errno);
    abort();
    throw std::runtime_error("cannot reserve " + std::to_string(bytes / 1024) + " KiB for " +
                             base_name_ + ".bag in " + out_dir_ + ": " + why);
  }
  bag_ = std::make_unique<rosbag::Bag>();
  bag_->setCompression(compression_);
  try {
    bag_->open(active_path_, rosbag::bagmode::Write);
  } catch (const rosbag::BagIOException& e) {
    abortAndThrow(e);
  } catch (...) {
    abort();
    throw;
  }
}

void BagWriter::writeStatus(const ros::Time& t, const ssosil_msgs::EpisodeStatus& status) {
  write(STATUS_TOPIC, t, status);
}

void BagWriter::writeImage(const ros::Time& t, const sensor_msgs::Image& image) {
  write(IMAGE_TOPIC, t, image);
  digest_.addImage(t.toNSec(), image.width, image.height, image.data.data(), image.data.size());
}

void BagWriter::writeAction(const ros::Time& t, const ssosil_msgs::Action& action) {
  write(ACTION_TOPIC, t, action);
  digest_.addAction(t.toNSec(), action);
}

void BagWriter::writeInfo(const ros::Time& t, ssosil_msgs::EpisodeInfo& info, InfoSchema schema) {
  info.content_digest = schema == InfoSchema::CURRENT ? digest_.text() : std::string();
  try {
    writeEpisodeInfo(*bag_, t, info, schema);
  } catch (const rosbag::BagIOException& e) {
    throwWithCause(e, errno);
  }
}

void BagWriter::throwWithCause(const rosbag::BagIOException& e, int err) {
  throw std::runtime_error(std::string(e.what()) +
                           (err ? std::string(": ") + std::strerror(err) : ""));
}

void BagWriter::abortAndThrow(const rosbag::BagIOException& e) {
  const int err = errno;
  abort();
  throwWithCause(e, err);
}

void BagWriter::removeActive() {
  std::remove(active_path_.c_str());
  active_path_.clear();
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
}

std::string BagWriter::finalize() {
  if (!bag_) throw std::logic_error("BagWriter::finalize without an open bag");
  try {
    bag_->close();  // writes the last chunk and the index: fails on a full disk
  } catch (const rosbag::BagIOException& e) {
    abortAndThrow(e);
  } catch (...) {
    abort();
    throw;
  }
  bag_.reset();
  // Give back what the reservation held beyond the bag's end.
  struct stat st {};
  if (::fstat(lock_fd_, &st) == 0) ::ftruncate(lock_fd_, st.st_size);
  std::string final_path = out_dir_ + "/" + base_name_ + ".bag";
  for (int n = 1; fileExists(final_path); ++n)
    final_path = out_dir_ + "/" + base_name_ + "_dup" + std::to_string(n) + ".bag";
  if (std::rename(active_path_.c_str(), final_path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + active_path_ + " to " + final_path + ": " +
                             std::strerror(errno));
  active_path_.clear();
  ::close(lock_fd_);
  lock_fd_ = -1;
  return final_path;
}

void BagWriter::abort() {
  if (bag_) {
    try {
      bag_->close();
      bag_.reset();
    } catch (const std::exception&) {
      // An I/O error inside the reserved space (not a full disk): rosbag's file cannot be
      // closed, and destroying the Bag would throw from its destructor. Its file is pointed
      // at /dev/null and the Bag left allocated, so the process goes on.
      detachFromDisk(fs::weakly_canonical(active_path_).string(), lock_fd_);
      bag_.release();
    }
  }
  if (lock_fd_ >= 0) removeActive();  // also after a failed rename
}

}  // namespace ssosil_demo_bag
