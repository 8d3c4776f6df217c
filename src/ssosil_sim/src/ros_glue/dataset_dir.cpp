#include "ros_glue/dataset_dir.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>

#include <rosbag/bag.h>
#include <ssosil_demo_bag/episode_info.h>
#include <ssosil_demo_bag/format.h>

namespace ssosil_sim {
namespace {

const char* INDEX_HEADER = "file,env,task_id,task_name,seed,success,steps,image_width,image_height";
const std::string ACTIVE_SUFFIX = ".bag.active";

bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string indexLine(const std::string& file, const ssosil_msgs::EpisodeInfo& info) {
  char line[512];
  std::snprintf(line, sizeof(line), "%s,%s,%d,\"%s\",%u,%d,%u,%u,%u", file.c_str(),
                info.env.c_str(), info.task_id, info.task_name.c_str(), info.seed,
                info.success ? 1 : 0, info.steps, info.image_width, info.image_height);
  return line;
}

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (!d) throw std::runtime_error("cannot list " + dir + ": " + std::strerror(errno));
  while (const dirent* e = ::readdir(d)) names.emplace_back(e->d_name);
  ::closedir(d);
  return names;
}

// The partial bag at `path` unless a live writer holds its lock.
bool removeIfAbandoned(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool abandoned = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  if (abandoned) ::unlink(path.c_str());
  ::close(fd);
  return abandoned;
}

// The episode info of a bag this recorder wrote, or nothing for any other file.
std::optional<ssosil_msgs::EpisodeInfo> recordedInfo(const std::string& path) {
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    const ssosil_demo_bag::RecordedInfo r = ssosil_demo_bag::readEpisodeInfo(bag);
    if (r.schema == ssosil_demo_bag::InfoSchema::CURRENT) return r.info;
  } catch (const ros::Exception&) {  // not a bag, or a damaged one
  } catch (const ssosil_demo_bag::FormatError&) {
  }
  return std::nullopt;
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

std::string episodeBaseName(const std::string& env, int task_id, std::uint32_t seed) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%s_task%02d_seed%06u", env.c_str(), task_id, seed);
  return buf;
}

DatasetIndex::DatasetIndex(const std::string& out_dir) : path_(out_dir + "/index.csv") {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path_ + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX) != 0) {
    const int err = errno;
    ::close(fd_);
    throw std::runtime_error("cannot lock " + path_ + ": " + std::strerror(err));
  }
}

DatasetIndex::~DatasetIndex() { ::close(fd_); }  // releases the lock

std::set<std::string> DatasetIndex::files() const {
  std::string text;
  char buf[65536];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd_, buf, sizeof(buf), at);
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
  }
  std::set<std::string> names;
  std::size_t start = text.find('\n');  // after the header
  while (start != std::string::npos && start + 1 < text.size()) {
    const std::size_t end = text.find('\n', start + 1);
    const std::string line = text.substr(start + 1, end - start - 1);
    names.insert(line.substr(0, line.find(',')));
    start = end;
  }
  return names;
}

void DatasetIndex::append(const std::string& file, const ssosil_msgs::EpisodeInfo& info) {
  struct stat st {};
  if (::fstat(fd_, &st) != 0)
    throw std::runtime_error("cannot stat " + path_ + ": " + std::strerror(errno));
  const std::string text = (st.st_size == 0 ? std::string(INDEX_HEADER) + "\n" : std::string()) +
                           indexLine(file, info) + "\n";
  const ssize_t n = ::write(fd_, text.data(), text.size());
  if (n == static_cast<ssize_t>(text.size())) return;
  const int err = n < 0 ? errno : ENOSPC;
  // A short write (the disk filled up) is taken back: the index ends with a whole line.
  if (n > 0 && ::ftruncate(fd_, st.st_size) != 0) {
    throw std::runtime_error("cannot write " + path_ + " (" + std::strerror(err) +
                             ") nor cut its half line: " + std::strerror(errno));
  }
  throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(err));
}

DirRecovery recoverDatasetDir(const std::string& out_dir) {
  DirRecovery recovery;
  struct stat st;
  if (::stat(out_dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return recovery;
  DatasetIndex index(out_dir);
  const std::set<std::string> indexed = index.files();
  static const std::regex EPISODE_BAG(R"((.+)_task(\d{2,9})_seed(\d{6,10})\.bag)");
  for (const std::string& name : listDir(out_dir)) {
    const std::string path = out_dir + "/" + name;
    if (endsWith(name, ACTIVE_SUFFIX)) {
      if (removeIfAbandoned(path)) recovery.removed.push_back(name);
      continue;
    }
    if (!endsWith(name, ".bag")) continue;
    // Renamed, so complete; the recorder was killed before it wrote the index line.
    if (!indexed.count(name)) {
      const std::optional<ssosil_msgs::EpisodeInfo> info = recordedInfo(path);
      if (!info) continue;  // not a bag of ours: not part of the dataset's index
      index.append(name, *info);
      recovery.indexed.push_back(name);
    }
    std::smatch m;
    if (!std::regex_match(name, m, EPISODE_BAG)) continue;  // a `_dup` or foreign name
    if (std::stoull(m[3]) > UINT32_MAX) continue;
    ssosil_msgs::EpisodeInfo episode;
    episode.env = m[1];
    episode.task_id = std::stoi(m[2]);
    episode.seed = static_cast<std::uint32_t>(std::stoul(m[3]));
    recovery.recorded.push_back(episode);
  }
  return recovery;
}

}  // namespace ssosil_sim
