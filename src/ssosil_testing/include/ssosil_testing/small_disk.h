#pragma once

// A small tmpfs mounted for one test, to fill up on purpose (mount(2) needs root, which the
// test command has; elsewhere mounted() is false and why() says so, for GTEST_SKIP).

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

namespace ssosil_testing {

class SmallDisk {
 public:
  explicit SmallDisk(std::size_t bytes) {
    char dir[] = "/tmp/ssosil_small_disk_XXXXXX";
    if (!::mkdtemp(dir)) {
      why_ = std::string("mkdtemp: ") + std::strerror(errno);
      return;
    }
    path_ = dir;
    const std::string options = "size=" + std::to_string(bytes) + ",mode=0755";
    if (::mount("tmpfs", dir, "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0) {
      why_ = std::string("cannot mount a tmpfs (needs root): ") + std::strerror(errno);
      ::rmdir(dir);
      return;
    }
    mounted_ = true;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(path_.c_str(), MNT_DETACH);
    if (!path_.empty()) ::rmdir(path_.c_str());
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& path() const { return path_; }
  const std::string& why() const { return why_; }

 private:
  std::string path_;
  std::string why_;
  bool mounted_ = false;
};

}  // namespace ssosil_testing
