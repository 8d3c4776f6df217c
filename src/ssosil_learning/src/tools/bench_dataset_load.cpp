// Dataset loading benchmark: DemoDataset::load of a bag directory beside two baselines on
// the same files in the same process: a plain sequential read of the bytes (read(2) into a
// buffer) and a sequential rosbag read of every image message (one rosbag::Bag reused).
// Prints seconds, MB/s, the ratios, and resident memory against the raw pixel bytes.
#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>

#include "ssosil_learning/demo_dataset.h"

namespace {

double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

long residentKiB() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

std::vector<std::string> bags(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".bag") == 0) out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

double plainRead(const std::vector<std::string>& files, std::size_t* bytes) {
  std::vector<char> buf(1 << 20);
  *bytes = 0;
  const double t0 = now();
  for (const std::string& f : files) {
    const int fd = ::open(f.c_str(), O_RDONLY);
    if (fd < 0) continue;
    for (ssize_t n; (n = ::read(fd, buf.data(), buf.size())) > 0;) *bytes += n;
    ::close(fd);
  }
  return now() - t0;
}

double rosbagRead(const std::vector<std::string>& files, std::size_t* pixels) {
  *pixels = 0;
  const double t0 = now();
  rosbag::Bag bag;
  for (const std::string& f : files) {
    bag.open(f, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery("/image"));
    for (const rosbag::MessageInstance& m : view)
      if (auto img = m.instantiate<sensor_msgs::Image>()) *pixels += img->data.size();
    bag.close();
  }
  return now() - t0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_dataset_load DIR\n");
    return 1;
  }
  const std::string dir = argv[1];
  const std::vector<std::string> files = bags(dir);
  if (files.empty()) {
    std::fprintf(stderr, "no bags in %s\n", dir.c_str());
    return 1;
  }
  std::size_t bytes = 0, pixels = 0;
  plainRead(files, &bytes);  // warm the page cache so every reader sees the same cache
  const double t_plain = plainRead(files, &bytes);
  const double t_rosbag = rosbagRead(files, &pixels);
  const long rss0 = residentKiB();
  const double t0 = now();
  const auto dataset = ssosil_learning::DemoDataset::load(dir);
  const double t_load = now() - t0;
  const long rss1 = residentKiB();
  const double raw_mib = dataset.pixelBytes() / 1048576.0;
  const double rss_mib = (rss1 - rss0) / 1024.0;
  std::printf("bench_dataset_load bags=%zu bytes_on_disk=%zu raw_pixels_MiB=%.0f\n",
              files.size(), bytes, raw_mib);
  std::printf("plain_read   %.2f s  %.0f MB/s (disk bytes)\n", t_plain, bytes / t_plain / 1e6);
  std::printf("rosbag_read  %.2f s  (sequential, one Bag reused, instantiate Image)\n",
              t_rosbag);
  std::printf("dataset_load %.2f s  episodes=%zu frames=%zu\n", t_load, dataset.numEpisodes(),
              dataset.totalFrames());
  std::printf("speed ratio load/plain_read=%.2f load/rosbag_read=%.2f (goal >= 0.5 vs plain read)\n",
              t_plain / t_load, t_rosbag / t_load);
  std::printf("resident memory of the dataset %.0f MiB = %.3fx raw pixels (goal <= 1.3x)\n",
              rss_mib, rss_mib / raw_mib);
  return 0;
}
