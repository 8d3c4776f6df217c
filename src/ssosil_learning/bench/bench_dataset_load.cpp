// bench_dataset_load: DemoDataset::load of a bag directory beside three baselines on the
// same files in the same process (bench_dataset_load --help).
#include <dirent.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>
#include <ssosil_demo_bag/format.h>

#include "ssosil_learning/data/demo_dataset.h"
#include "tool_cli.h"

namespace {

using namespace ssosil_learning;

const char* DESCRIPTION =
    "Dataset loading benchmark: DemoDataset::load of the bag directory DIR beside three\n"
    "baselines on the same files in the same process:\n"
    "  plain_read   read(2) of every file's bytes into a reused buffer (what \"reading the\n"
    "               dataset\" costs at the least);\n"
    "  rosbag_read  rosbag's own sequential read of every image message (one Bag reused, one\n"
    "               thread, sensor_msgs::Image instantiated): the decode cost of the bags;\n"
    "  fresh_fill   writing the raw pixel bytes once into fresh memory, with the loader's\n"
    "               page advice and thread count: the cost of the memory any loader that\n"
    "               keeps the pixels must fill.\n"
    "--cold drops the page cache (root) before each file reader, so the readers see the disk;\n"
    "otherwise the cache is warmed first and every reader sees it warm.\n"
    "Prints seconds, MB/s, the ratios and resident memory against the raw pixel bytes.\n";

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

// Empties the page cache so the next reader reads from the disk.
void dropPageCache() {
  ::sync();
  std::ofstream f("/proc/sys/vm/drop_caches");
  f << "3\n";
  f.flush();
  if (!f) throw cli::UsageError("--cold: cannot write /proc/sys/vm/drop_caches (needs root)");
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
    rosbag::View view(bag, rosbag::TopicQuery(ssosil_demo_bag::IMAGE_TOPIC));
    for (const rosbag::MessageInstance& m : view)
      if (auto img = m.instantiate<sensor_msgs::Image>()) *pixels += img->data.size();
    bag.close();
  }
  return now() - t0;
}

// One write of `bytes` into fresh anonymous memory with huge-page advice (as the loader),
// split over `threads` threads.
double freshFill(std::size_t bytes, int threads) {
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED)
    throw std::runtime_error("fresh_fill: cannot map " + std::to_string(bytes) + " bytes");
  ::madvise(p, bytes, MADV_HUGEPAGE);
  auto* base = static_cast<std::uint8_t*>(p);
  const std::size_t part = bytes / threads;
  const double t0 = now();
  std::vector<std::thread> workers;
  for (int w = 1; w < threads; ++w)
    workers.emplace_back(
        [=] { std::memset(base + w * part, 1, w + 1 == threads ? bytes - w * part : part); });
  std::memset(base, 1, threads == 1 ? bytes : part);
  for (std::thread& t : workers) t.join();
  const double t = now() - t0;
  ::munmap(p, bytes);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(DESCRIPTION, "bench_dataset_load");
  // All positionals are collected so that a wrong count keeps its own exit status (1).
  std::vector<std::string> dirs;
  bool cold = false;
  int repeat = 1;
  // One explicit count for the loader and the fill, so both get the same parallelism.
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  app.add_option("DIR", dirs, "directory of demo bags (exactly one)");
  app.add_option("--threads", threads,
                 "threads of the loader and of fresh_fill (default: the cores)")
      ->capture_default_str();
  app.add_flag("--cold", cold, "drop the page cache before each reader (root)");
  app.add_option("--repeat", repeat, "load this many times (later loads reuse freed memory)")
      ->capture_default_str();
  return cli::runTool(
      app, argc, argv,
      [&] {
        if (dirs.size() != 1) {
          std::cerr << "bench_dataset_load: give one DIR (got " << dirs.size()
                    << ")\n(see bench_dataset_load --help)\n";
          return 1;
        }
        const std::string dir = dirs[0];
        if (threads < 1) throw cli::UsageError("--threads must be at least 1");
        DatasetLoadOptions options;
        options.num_threads = threads;
        const std::vector<std::string> files = bags(dir);
        if (files.empty()) {
          std::fprintf(stderr, "no bags in %s\n", dir.c_str());
          return 1;
        }
        std::size_t bytes = 0, pixels = 0;
        auto prepare = [&] {
          if (cold) dropPageCache();
        };
        if (!cold) plainRead(files, &bytes);  // warm the page cache for every reader alike
        prepare();
        const double t_plain = plainRead(files, &bytes);
        prepare();
        const double t_rosbag = rosbagRead(files, &pixels);
        prepare();
        const long rss0 = residentKiB();
        const double t0 = now();
        const auto dataset = DemoDataset::load(dir, options);
        const double t_load = now() - t0;
        const long rss1 = residentKiB();
        for (int r = 1; r < repeat; ++r) {
          // Again into memory the process has filled before (freed by the previous load).
          DemoDataset again;
          const double t1 = now();
          again = DemoDataset::load(dir, options);
          std::printf("dataset_load again (memory reused) %.2f s\n", now() - t1);
        }
        // While the dataset is held, so this memory is as fresh as the loader's was.
        const double t_fill = freshFill(dataset.pixelBytes(), threads);
        const double raw_mib = dataset.pixelBytes() / 1048576.0;
        const double rss_mib = (rss1 - rss0) / 1024.0;
        std::printf(
            "bench_dataset_load bags=%zu bytes_on_disk=%zu raw_pixels_MiB=%.0f page_cache=%s "
            "threads=%d\n",
            files.size(), bytes, raw_mib, cold ? "cold" : "warm", threads);
        std::printf("plain_read   %6.2f s  %5.0f MB/s of disk bytes\n", t_plain,
                    bytes / t_plain / 1e6);
        std::printf("rosbag_read  %6.2f s  %5.0f MB/s of pixels (one thread, instantiate Image)\n",
                    t_rosbag, pixels / t_rosbag / 1e6);
        std::printf(
            "fresh_fill   %6.2f s  %5.0f MB/s (one write of the raw pixel bytes into fresh "
            "memory, %d threads as the loader)\n",
            t_fill, dataset.pixelBytes() / t_fill / 1e6, threads);
        std::printf("dataset_load %6.2f s  %5.0f MB/s of pixels, episodes=%zu frames=%zu\n", t_load,
                    dataset.pixelBytes() / t_load / 1e6, dataset.numEpisodes(),
                    dataset.totalFrames());
        std::printf(
            "speed ratio load/plain_read=%.2f (goal >= 0.5) load/rosbag_read=%.2f "
            "load/fresh_fill=%.2f\n",
            t_plain / t_load, t_rosbag / t_load, t_fill / t_load);
        std::printf("resident memory of the dataset %.0f MiB = %.3fx raw pixels (goal <= 1.3x)\n",
                    rss_mib, rss_mib / raw_mib);
        return 0;
      },
      2);
}
