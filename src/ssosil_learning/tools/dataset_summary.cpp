// dataset_summary: statistics of a directory of demo bags.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "tool_cli.h"

namespace {

const char* DESCRIPTION =
    "Prints the env, episode count, episodes per task (with task names), episode length\n"
    "(steps) min/mean/max, expert success rate, bytes on disk and bytes per frame of the\n"
    "demo bags in DIR. Every bag is read and validated; a broken one is an error (exit\n"
    "status 1) unless --skip-invalid, which lists the skipped files and why instead. A\n"
    "directory mixing envs, image sizes or action types is refused either way, naming the\n"
    "bags that differ from the first.\n"
    "\n"
    "Each bag's content digest (recorded in its episode info) is checked against the frames\n"
    "and actions read; a mismatch is an error like any broken bag. Bags without a digest\n"
    "(stock `rosbag record`, bags recorded before digests) are read and counted as not\n"
    "verified; --verify makes them an error too, listing them.\n"
    "\n"
    "Bags without episode info (a stock `rosbag record` of the sim's image, action and\n"
    "status topics during a policy or teleop run) are listed under sources with the topics\n"
    "read and their task (from the status topic, else unknown).\n";

std::string bytesText(double b) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (b >= 1024.0 && u < 4) {
    b /= 1024.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), u == 0 ? "%.0f %s" : "%.2f %s", b, units[u]);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ssosil_learning;
  CLI::App app(DESCRIPTION, "dataset_summary");
  std::string dir;
  bool skip_invalid = false, verify = false;
  app.add_option("DIR", dir, "directory of demo bags")->required();
  std::string robot_file;
  app.add_option("--robot", robot_file,
                 "robot file of bags recorded from a robot's topics (its camera and commands)");
  app.add_flag("--skip-invalid", skip_invalid, "list broken bags and why instead of failing");
  app.add_flag("--verify", verify, "bags without a content digest are an error too");
  return cli::runTool(app, argc, argv, [&] {
    DatasetLoadOptions load = robotLoadOptions(robot_file);
    load.skip_invalid = skip_invalid;
    load.keep_frames = false;  // validate every frame, keep none: summaries of big datasets
    const DemoDataset ds = DemoDataset::load(dir, load);
    const std::vector<EpisodeTruth> truth = readEpisodeTruth(ds);

    int min_len = ds.episode(0).numSteps(), max_len = min_len;
    double sum_len = 0.0;
    std::size_t successes = 0;
    std::map<int, std::pair<std::string, std::size_t>> per_task;
    std::map<std::string, std::size_t> per_source;
    for (std::size_t i = 0; i < ds.numEpisodes(); ++i) {
      const int len = ds.episode(i).numSteps();
      min_len = std::min(min_len, len);
      max_len = std::max(max_len, len);
      sum_len += len;
      if (truth[i].success) ++successes;
      auto& entry = per_task[truth[i].task_id];
      if (entry.first.empty())
        entry.first = truth[i].taskKnown() ? truth[i].task_name : "(unknown: no episode info)";
      ++entry.second;
      ++per_source[truth[i].source.empty() ? "-" : truth[i].source];
    }
    const double n = static_cast<double>(ds.numEpisodes());

    std::printf("dataset      %s\n", dir.c_str());
    std::printf("env          %s\n", ds.env().c_str());
    std::printf("episodes     %zu\n", ds.numEpisodes());
    std::printf("image        %dx%d rgb8\n", ds.imageWidth(), ds.imageHeight());
    std::printf("actions      %s, dim %d\n", ds.discreteActions() ? "discrete" : "continuous",
                ds.actionDim());
    std::printf("length       min %d  mean %.1f  max %d steps\n", min_len, sum_len / n, max_len);
    std::printf("success      %.1f%% (%zu/%zu)\n", 100.0 * successes / n, successes,
                ds.numEpisodes());
    std::printf("frames       %zu (%s of raw pixels)\n", ds.totalFrames(),
                bytesText(static_cast<double>(ds.totalFrames()) * ds.frameBytes()).c_str());
    std::printf("on disk      %s, %.0f bytes per frame (raw %zu)\n",
                bytesText(static_cast<double>(ds.bytesOnDisk())).c_str(),
                static_cast<double>(ds.bytesOnDisk()) / static_cast<double>(ds.totalFrames()),
                ds.frameBytes());
    std::printf("fingerprint  %s\n", ds.fingerprint().c_str());
    std::printf("per task\n");
    for (const auto& kv : per_task)
      std::printf("  %4d  %-28s %zu\n", kv.first, kv.second.first.c_str(), kv.second.second);
    std::printf("sources\n");
    for (const auto& kv : per_source) std::printf("  %-34s %zu\n", kv.first.c_str(), kv.second);
    for (std::size_t i = 0; i < ds.numEpisodes(); ++i)
      if (!truth[i].topics.empty())
        std::printf("  %s: %s (%s), task %s\n", truth[i].source.c_str(), ds.episode(i).file.c_str(),
                    truth[i].topics.c_str(),
                    truth[i].taskKnown() ? std::to_string(truth[i].task_id).c_str() : "unknown");
    std::vector<std::string> unverified;
    for (std::size_t i = 0; i < ds.numEpisodes(); ++i)
      if (!ds.episode(i).verified) unverified.push_back(ds.episode(i).file);
    std::printf("verified     %zu of %zu bags by their content digest\n",
                ds.numEpisodes() - unverified.size(), ds.numEpisodes());
    for (const std::string& f : unverified) std::printf("  no digest: %s\n", f.c_str());
    std::printf("skipped      %zu\n", ds.skipped().size());
    for (const std::string& s : ds.skipped()) std::printf("  %s\n", s.c_str());
    if (verify && !unverified.empty()) {
      std::cerr << "dataset_summary: --verify: " << unverified.size()
                << " bag(s) carry no content digest (listed above)\n";
      return 1;
    }
    return 0;
  });
}
