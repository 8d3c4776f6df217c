// System test of eval.launch (eval.test): on a tiny one-task pinpad dataset collected by the
// expert, a teacher trained here succeeds well above the random policy (also conditioned on
// another demonstrator's demos), all measured by eval.launch in this test, and the result
// files carry their provenance.
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_testing/free_port.h>
#include <ssosil_testing/node_test.h>
#include <nlohmann/json.hpp>

#include "system_test_files.h"

namespace {

using ssosil_test::lineCount;
using ssosil_test::readFile;
using ssosil_test::tail;

// Runs a shell command, output to `log`; returns its exit status (-1 if it did not exit).
int run(const std::string& command, const std::string& log) {
  const std::string full = command + " >" + log + " 2>&1";
  const int status = std::system(full.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The "mean" row of summary.csv as column -> value.
std::map<std::string, std::string> meanRow(const std::string& path) {
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
  std::map<std::string, std::string> row;
  while (std::getline(in, line)) {
    if (line.rfind("mean,", 0) != 0) continue;
    std::stringstream ls(line);
    std::size_t i = 0;
    for (std::string f; std::getline(ls, f, ',') && i < names.size(); ++i) row[names[i]] = f;
  }
  return row;
}

double successOf(const std::string& out_dir) {
  const auto row = meanRow(out_dir + "/summary.csv");
  const auto it = row.find("train_success");
  return it == row.end() || it->second.empty() ? -1.0 : std::stod(it->second);
}

TEST(EvalLaunch, TrainedPolicySucceedsWellAboveRandom) {
  ros::NodeHandle pnh("~");
  std::string work, config;
  int expected = 0, task = 0;
  ASSERT_TRUE(pnh.getParam("work_dir", work));
  ASSERT_TRUE(pnh.getParam("expected_bags", expected));
  ASSERT_TRUE(pnh.getParam("task", task));
  ASSERT_TRUE(pnh.getParam("config", config));
  const std::string demos = work + "/demos";

  // Collection runs on its own; its collector says when every episode is recorded.
  const std::string collection = ssosil_test::waitForCollection("collect", 120.0);
  ASSERT_EQ(collection, "");
  ASSERT_EQ(lineCount(demos + "/index.csv"), expected + 1) << "collection did not finish";

  // Every other task is held out (it has no demos); 10 % of task `task` is kept for
  // conditioning (the labels' validation section).
  std::string held_out;
  for (int t = 0; t < 30; ++t)
    if (t != task) held_out += (held_out.empty() ? "" : ",") + std::to_string(t);
  const std::string labels = demos + "/labels.yaml";
  ASSERT_EQ(run("rosrun ssosil_learning make_split --dataset " + demos +
                    " --fraction 1 --validation 0.1 --held-out " + held_out + " --out " + labels,
                work + "/split.log"),
            0)
      << tail(work + "/split.log");

  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run("rosrun ssosil_learning train --config " + config + " --dataset " + demos +
                    " --labels " + labels + " --run-dir " + work + "/run",
                work + "/train.log"),
            0)
      << tail(work + "/train.log");
  const double train_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // eval.launch with its own sim (namespace eval_sim, beside the collection's).
  const std::string common = "roslaunch ssosil eval.launch env:=pinpad dataset:=" + demos +
                             " trials:=30 seeds:=0,1 ns:=eval_sim episode_timeout:=20";
  ASSERT_EQ(run(common + " checkpoint:=" + work + "/run out:=" + work + "/eval_policy videos:=1",
                work + "/eval_policy.log"),
            0)
      << tail(work + "/eval_policy.log");
  ASSERT_EQ(
      run(common + " policy:=random out:=" + work + "/eval_random", work + "/eval_random.log"), 0)
      << tail(work + "/eval_random.log");

  const double policy = successOf(work + "/eval_policy");
  const double random = successOf(work + "/eval_random");
  std::printf("trained %.1f s; success: policy %.2f, random %.2f (2 seeds x 30 trials)\n", train_s,
              policy, random);
  ASSERT_GE(policy, 0.0) << readFile(work + "/eval_policy/summary.csv");
  ASSERT_GE(random, 0.0) << readFile(work + "/eval_random/summary.csv");
  EXPECT_LE(random, 0.15) << "random actions should rarely press the two pads in order";
  EXPECT_GE(policy, random + 0.3) << "the trained policy should be well above random";

  // Demos of another demonstrator (collect.launch demonstrator:=hesitant, recorded as the
  // bags' source) condition the same policy through eval.launch demos:=.
  // Under a master of its own: this test's master has other sims' /clock, which would run
  // the collector's sim-time waits out at once.
  const std::string other = work + "/hesitant";
  const std::string port = std::to_string(ssosil_testing::freePort());
  ASSERT_EQ(run("ROS_MASTER_URI=http://localhost:" + port + " roslaunch -p " + port +
                    " ssosil collect.launch env:=pinpad tasks:=" + std::to_string(task) +
                    " episodes_per_task:=5 seed:=9100 demonstrator:=hesitant out:=" + other,
                work + "/collect_hesitant.log"),
            0)
      << tail(work + "/collect_hesitant.log");
  ASSERT_EQ(run("rosrun ssosil_learning dataset_summary " + other, work + "/hesitant.txt"), 0);
  EXPECT_NE(readFile(work + "/hesitant.txt").find("hesitant"), std::string::npos)
      << readFile(work + "/hesitant.txt");
  ASSERT_EQ(run(common + " checkpoint:=" + work + "/run demos:=" + other + " out:=" + work +
                    "/eval_hesitant",
                work + "/eval_hesitant.log"),
            0)
      << tail(work + "/eval_hesitant.log");
  const double hesitant = successOf(work + "/eval_hesitant");
  std::printf("success with the hesitant demonstrator's demos: %.2f\n", hesitant);
  EXPECT_GE(hesitant, random + 0.3) << readFile(work + "/eval_hesitant/summary.csv");
  const auto hj = nlohmann::json::parse(readFile(work + "/eval_hesitant/results.json"));
  EXPECT_EQ(hj["config"]["conditioning_demos"], other);
  for (const auto& t : hj["trials"])
    EXPECT_NE(t["demo"].get<std::string>().find("_seed00910"), std::string::npos) << t.dump();

  // The result files record config, checkpoint, seeds, dataset fingerprint, commit, time.
  const std::string json = readFile(work + "/eval_policy/results.json");
  for (const char* key : {"\"config\"", "\"checkpoints\"", "\"seeds\"", "\"dataset_fingerprint\"",
                          "\"git_commit\"", "\"compute_seconds\"", "\"ci95\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  const std::string md = readFile(work + "/eval_policy/results.md");
  EXPECT_NE(md.find("| one-shot (checkpoint) |"), std::string::npos) << md;
  EXPECT_NE(md.find("/60, 95 % CI "), std::string::npos) << "2 seeds x 30 trials pooled: " << md;
  EXPECT_NE(md.find("/run"), std::string::npos);
  EXPECT_EQ(lineCount(work + "/eval_policy/trials.csv"), 1 + 2 * 30);

  // videos:=1: the first seed's first success and first failure of the training tasks
  // (every other task is held out here and has no demo), named for their outcome.
  std::vector<std::string> videos;
  for (const auto& e : std::filesystem::directory_iterator(work + "/eval_policy/videos"))
    videos.push_back(e.path().filename().string());
  std::sort(videos.begin(), videos.end());
  ASSERT_GE(videos.size(), 1u) << md;
  ASSERT_LE(videos.size(), 2u);
  for (const std::string& v : videos) {
    EXPECT_EQ(v.rfind("train_seed0_trial", 0), 0u) << v;
    EXPECT_TRUE(v.find("_success.webm") != std::string::npos ||
                v.find("_failure.webm") != std::string::npos)
        << v;
    EXPECT_NE(json.find("videos/" + v), std::string::npos) << "results.json lists " << v;
  }

  // The run's report page, in a real browser: every picture loads, every video plays.
  std::string scripts;
  ASSERT_TRUE(pnh.getParam("scripts", scripts));
  ASSERT_EQ(run("/usr/bin/python3 " + scripts + "/report_page.py " + work, work + "/page.log"), 0)
      << tail(work + "/page.log");
  ASSERT_EQ(run("/usr/bin/python3 " + scripts + "/tests/browser.py " + work + "/report.html",
                work + "/browser.json"),
            0)
      << tail(work + "/browser.json");
  const std::string out = readFile(work + "/browser.json");
  const auto media = nlohmann::json::parse(out.substr(out.rfind("{\"images\"")));
  EXPECT_EQ(media["videos"].size(), videos.size()) << out;
  for (const auto& v : media["videos"]) {
    EXPECT_TRUE(v["error"].is_null()) << v.dump();
    EXPECT_GT(v["duration"].get<double>(), 0.0) << v.dump();
  }
  for (const auto& i : media["images"]) EXPECT_TRUE(i["loaded"].get<bool>()) << i.dump();
}

// Pointmass trials record where each episode ended (from the sim's state): the random policy
// on the sample bags (every task held out, so each bag conditions a trial).
TEST(EvalLaunch, PointmassTrialsRecordWhereEpisodesEnd) {
  ros::NodeHandle pnh("~");
  std::string work, demos;
  ASSERT_TRUE(pnh.getParam("work_dir", work));
  ASSERT_TRUE(pnh.getParam("pointmass_demos", demos));
  const std::string labels = work + "/pointmass_labels.yaml";
  ASSERT_EQ(run("rosrun ssosil_learning make_split --dataset " + demos +
                    " --fraction 1 --held-out 0,1,2,3,4,5,6,7,8,9 --out " + labels,
                work + "/pointmass_split.log"),
            0)
      << tail(work + "/pointmass_split.log");
  const std::string out = work + "/eval_pointmass_random";
  ASSERT_EQ(run("roslaunch ssosil eval.launch env:=pointmass policy:=random dataset:=" + demos +
                    " labels:=" + labels + " trials:=10 seeds:=0 ns:=eval_pm_sim out:=" + out,
                work + "/eval_pointmass.log"),
            0)
      << tail(work + "/eval_pointmass.log");

  std::ifstream in(out + "/trials.csv");
  std::string header, line;
  std::getline(in, header);
  ASSERT_NE(header.find(",final_target_distance,final_distractor_distance,min_target_distance"),
            std::string::npos)
      << header;
  // The distance columns, found by name.
  std::vector<std::string> names;
  {
    std::stringstream hs(header);
    for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  }
  std::vector<std::size_t> cols;
  for (const char* name :
       {"final_target_distance", "final_distractor_distance", "min_target_distance"})
    cols.push_back(std::find(names.begin(), names.end(), name) - names.begin());
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    // Final distance to target and distractor, closest approach.
    std::vector<double> v;
    std::stringstream ls(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();  // an empty last cell
    ASSERT_EQ(cells.size(), names.size()) << line;
    for (std::size_t i : cols) {
      ASSERT_FALSE(cells[i].empty()) << "no distance in: " << line;
      v.push_back(std::stod(cells[i]));
    }
    EXPECT_GT(v[0], 0.0) << line;
    EXPECT_GT(v[1], 0.0) << line;
    EXPECT_LE(v[2], v[0]) << "closest approach above the final distance: " << line;
  }
  EXPECT_EQ(rows, 10);
  const std::string md = readFile(out + "/results.md");
  EXPECT_NE(md.find("Where failed episodes ended"), std::string::npos) << md;
}

}  // namespace

int main(int argc, char** argv) { return ssosil_testing::runNodeTests(argc, argv, "test_eval"); }
