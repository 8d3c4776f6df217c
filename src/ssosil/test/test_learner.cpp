// System test of train.launch and the learner's /relabel service (learner.test): the launch
// runs teacher -> relabel -> student on a tiny pinpad dataset collected by the expert;
// /relabel is refused while it trains and for bad requests (nothing written), makes the
// next round's pseudo-pairs once the pipeline is done, and answers concurrent callers one at
// a time.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_msgs/Relabel.h>
#include <ssosil_msgs/TrainingProgress.h>
#include <ssosil_testing/node_test.h>

#include "system_test_files.h"

namespace {

using ssosil_test::lineCount;
using ssosil_test::readFile;
using ssosil_test::tail;

namespace fs = std::filesystem;

class ProgressWatcher {
 public:
  explicit ProgressWatcher(ros::NodeHandle& nh)
      : sub_(nh.subscribe("/progress", 100, &ProgressWatcher::onProgress, this)) {}
  std::string phase() {
    std::lock_guard<std::mutex> lock(m_);
    return phase_;
  }
  bool sawTraining() {
    std::lock_guard<std::mutex> lock(m_);
    return saw_training_;
  }

 private:
  void onProgress(const ssosil_msgs::TrainingProgress& msg) {
    std::lock_guard<std::mutex> lock(m_);
    phase_ = msg.phase;
    if (msg.step > 0) saw_training_ = true;
  }
  ros::Subscriber sub_;
  std::mutex m_;
  std::string phase_;
  bool saw_training_ = false;
};

ssosil_msgs::Relabel::Response callRelabel(int k, int round) {
  ssosil_msgs::Relabel srv;
  srv.request.k = k;
  srv.request.round = round;
  EXPECT_TRUE(ros::service::call("/relabel", srv)) << "the service call itself failed";
  return srv.response;
}

TEST(TrainLaunch, RunsThePipelineAndServesRelabel) {
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  std::string work, config;
  int expected = 0;
  ASSERT_TRUE(pnh.getParam("work_dir", work));
  ASSERT_TRUE(pnh.getParam("expected_bags", expected));
  ASSERT_TRUE(pnh.getParam("config", config));
  int workers = 1;  // > 1: data-parallel training (learner_worker_1 ... beside the learner)
  pnh.param("workers", workers, workers);
  const std::string demos = work + "/demos";
  const std::string runs = work + "/runs";

  const std::string collection = ssosil_test::waitForCollection("collect", 120.0);
  ASSERT_EQ(collection, "");
  ASSERT_EQ(lineCount(demos + "/index.csv"), expected + 1) << "collection did not finish";

  ProgressWatcher progress(nh);
  // Tasks 7 and 12 have demos; every other task is held out. Kept up after training.
  std::string held_out;
  for (int t = 0; t < 30; ++t)
    if (t != 7 && t != 12) held_out += (held_out.empty() ? "" : ",") + std::to_string(t);
  const std::string log = work + "/train.log";
  const std::string pid_file = work + "/train.pid";
  const std::string launch =
      "roslaunch ssosil train.launch env:=pinpad dataset:=" + demos + " config:=" + config +
      " run_dir:=" + runs + " labelled_fraction:=0.5 held_out_tasks:=[" + held_out +
      "] rounds:=1 k:=3 steps:=300 exit_when_done:=false warm_start:=true"
      " student_overrides:=\"['optim.grad_clip_norm=3']\"" +
      (workers > 1 ? " workers:=" + std::to_string(workers) +
                         " threads:=1 store:=127.0.0.1:" + std::to_string(29000 + ::getpid() % 1000)
                   : std::string());
  ASSERT_EQ(std::system(("(" + launch + " >" + log + " 2>&1 & echo $! >" + pid_file + ")").c_str()),
            0);
  ASSERT_TRUE(ros::service::waitForService("/relabel", ros::Duration(60.0))) << tail(log);

  // While the pipeline runs: refused, nothing written.
  const ssosil_msgs::Relabel::Response busy = callRelabel(3, 1);
  EXPECT_FALSE(busy.success);
  EXPECT_NE(busy.message.find("busy"), std::string::npos) << busy.message;

  ssosil_testing::waitUntil(
      [&] { return progress.phase() == "done" || progress.phase() == "failed"; }, 300.0);
  ASSERT_EQ(progress.phase(), "done") << tail(log);
  EXPECT_TRUE(progress.sawTraining()) << "no step progress was published";

  for (const char* f :
       {"pipeline.yaml", "labels.yaml", "teacher/latest", "student_1/latest",
        "relabel_round_1/pseudo_pairs.csv", "relabel_round_1/relabel.yaml", "report/report.md"})
    EXPECT_TRUE(fs::exists(runs + "/" + f)) << f;
  const std::string pairs1 = readFile(runs + "/relabel_round_1/pseudo_pairs.csv");
  ASSERT_FALSE(pairs1.empty());
  // warm_start and student_overrides reach the student's config, not the teacher's.
  const std::string student_cfg = readFile(runs + "/student_1/config.yaml");
  EXPECT_NE(student_cfg.find("init_checkpoint: " + runs + "/teacher"), std::string::npos)
      << student_cfg;
  EXPECT_NE(student_cfg.find("grad_clip_norm: 3\n"), std::string::npos) << student_cfg;
  const std::string teacher_cfg = readFile(runs + "/teacher/config.yaml");
  EXPECT_EQ(teacher_cfg.find("grad_clip_norm: 3\n"), std::string::npos) << teacher_cfg;
  EXPECT_NE(readFile(log).find("student_1: weights from " + runs + "/teacher"), std::string::npos)
      << tail(log);
  if (workers > 1) {  // the other workers trained both phases with the learner
    const std::string out = readFile(log);
    for (int w = 1; w < workers; ++w)
      for (const char* phase : {"teacher", "student_1"})
        EXPECT_NE(out.find(std::string(phase) + ": worker " + std::to_string(w) + " from step 0"),
                  std::string::npos)
            << phase << ", worker " << w << ":\n"
            << tail(log);
  }

  // Bad requests: refused with a reason, no round written or overwritten.
  for (const auto& [k, round] :
       {std::pair{0, 1}, std::pair{1000, 1}, std::pair{3, 7}, std::pair{3, -2}}) {
    const ssosil_msgs::Relabel::Response r = callRelabel(k, round);
    EXPECT_FALSE(r.success) << "k " << k << " round " << round;
    EXPECT_NE(r.message.find("refused"), std::string::npos) << r.message;
  }
  EXPECT_EQ(readFile(runs + "/relabel_round_1/pseudo_pairs.csv"), pairs1);
  EXPECT_FALSE(fs::exists(runs + "/relabel_round_7"));

  // Round 0 = the next round: student_1's encoder relabels round 2.
  const ssosil_msgs::Relabel::Response ok = callRelabel(3, 0);
  ASSERT_TRUE(ok.success) << ok.message;
  EXPECT_EQ(ok.round, 2);
  EXPECT_GT(ok.num_unlabelled, 0u);
  EXPECT_EQ(ok.num_pairs, 3u * ok.num_unlabelled);
  EXPECT_GE(ok.tr_score, 0.0f);  // the bags carry the ground truth (evaluation only)
  EXPECT_LE(ok.tr_score, 1.0f);
  EXPECT_NE(ok.teacher_checkpoint.find("student_1"), std::string::npos) << ok.teacher_checkpoint;
  EXPECT_EQ(lineCount(runs + "/relabel_round_2/pseudo_pairs.csv"),
            static_cast<int>(ok.num_pairs) + 1);
  for (const std::string& f : ok.files) EXPECT_TRUE(fs::exists(f)) << f;
  EXPECT_EQ(readFile(runs + "/relabel_round_1/pseudo_pairs.csv"), pairs1);

  // Called from several clients at once: each call is answered whole (the node serves one at
  // a time), every answer is round 2's, and round 2 is one consistent directory: the same
  // pairs as the single call's, no staging or parked copy beside it.
  const std::string pairs2 = readFile(runs + "/relabel_round_2/pseudo_pairs.csv");
  std::vector<ssosil_msgs::Relabel::Response> answers(3);
  {
    std::vector<std::thread> clients;
    for (auto& a : answers) clients.emplace_back([&a] { a = callRelabel(3, 0); });
    for (std::thread& c : clients) c.join();
  }
  for (const auto& a : answers) {
    EXPECT_TRUE(a.success) << a.message;
    EXPECT_EQ(a.round, 2);
    EXPECT_EQ(a.num_pairs, ok.num_pairs);
  }
  EXPECT_EQ(readFile(runs + "/relabel_round_2/pseudo_pairs.csv"), pairs2);
  for (const auto& e : fs::directory_iterator(runs)) {
    const std::string name = e.path().filename();
    EXPECT_TRUE(name.find(".tmp") == std::string::npos && name.find(".old") == std::string::npos)
        << "left beside the rounds: " << name;
  }

  // Stopped like Ctrl-C, and waited for (bounded), so the next test starts on a quiet graph.
  std::system(("pid=$(cat " + pid_file + "); kill -INT $pid 2>/dev/null; " +
               "timeout 30 tail --pid=$pid -f /dev/null")
                  .c_str());
}

}  // namespace

int main(int argc, char** argv) { return ssosil_testing::runNodeTests(argc, argv, "test_learner"); }
