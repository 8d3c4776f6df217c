// The collector records an episode the recorder dropped again, and says so: this test
// answers for the recorder (recorder_ready, episode_recorded, episode_dropped) and drops
// on purpose. Task 0 (seed 40) is dropped once, task 1 (seed 41) every time, task 2
// (seed 42) gets no answer at its first attempt (the collector's timeout).
// collector_late_links.test runs the second case: the recorder is ready before its
// answers' links are up (as under load), and the collector must wait for them instead of
// losing the first answer and recording that episode twice.
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <ssosil_msgs/CollectionSummary.h>
#include <ssosil_msgs/EpisodeInfo.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/RecorderReady.h>
#include <ssosil_testing/node_test.h>

namespace {

using ssosil_testing::MessageLog;

class FakeRecorder {
 public:
  // drops: drop and withhold answers as the file's first case says; else answer each one.
  explicit FakeRecorder(ros::NodeHandle& nh, bool drops = true) : nh_(nh), drops_(drops) {
    ready_ = nh.advertise<ssosil_msgs::RecorderReady>("/sim/recorder_ready", 1, true);
    status_ = nh.subscribe("/sim/status", 100, &FakeRecorder::onStatus, this);
  }

  void advertiseAnswers() {
    auto recorded = nh_.advertise<ssosil_msgs::EpisodeInfo>("/sim/episode_recorded", 10);
    auto dropped = nh_.advertise<ssosil_msgs::EpisodeInfo>("/sim/episode_dropped", 10);
    std::vector<ssosil_msgs::EpisodeInfo> pending;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      recorded_ = recorded;
      dropped_ = dropped;
      pending.swap(pending_);
    }
    // Published at once, before any link is up: lost, as a real recorder's answer is when
    // the collector did not wait.
    for (const auto& info : pending) recorded.publish(info);
  }

  // Ready once the collector hears both answers (it starts at recorder_ready), so that no
  // answer is lost to a connection not yet made.
  bool announce() {
    advertiseAnswers();
    if (!ssosil_testing::waitUntil(
            [&] { return recorded_.getNumSubscribers() > 0 && dropped_.getNumSubscribers() > 0; }))
      return false;
    ready_.publish(ssosil_msgs::RecorderReady());
    return true;
  }

  // Ready at once; the answers' publishers come `delay` s later.
  void announceBeforeLinks(double delay) {
    ready_.publish(ssosil_msgs::RecorderReady());
    ros::WallDuration(delay).sleep();
    advertiseAnswers();
  }

  int attempts(int task) {
    std::lock_guard<std::mutex> lock(mutex_);
    return attempts_[task];
  }

 private:
  void onStatus(const ssosil_msgs::EpisodeStatus::ConstPtr& s) {
    if (!s->done) return;
    int attempt;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // One answer per episode: the sim may publish its final status more than once.
      if (!answered_.insert(s->episode).second) return;
      attempt = ++attempts_[s->task_id];
    }
    ssosil_msgs::EpisodeInfo info;
    info.env = "pointmass";
    info.task_id = s->task_id;
    info.seed = s->seed;
    info.steps = s->step;
    info.success = s->success;
    const bool drop = drops_ && ((s->task_id == 0 && attempt == 1) || s->task_id == 1);
    const bool silent = drops_ && s->task_id == 2 && attempt == 1;
    if (silent) return;
    ros::Publisher out;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!recorded_) {  // not advertised yet: answered when it is
        pending_.push_back(info);
        return;
      }
      out = drop ? dropped_ : recorded_;
    }
    out.publish(info);
  }

  ros::NodeHandle nh_;
  const bool drops_;
  std::mutex mutex_;
  std::map<int, int> attempts_;
  std::set<std::uint64_t> answered_;  // episodes
  std::vector<ssosil_msgs::EpisodeInfo> pending_;
  ros::Publisher recorded_, dropped_, ready_;
  ros::Subscriber status_;
};

TEST(CollectorRetry, DroppedEpisodesAreRecordedAgainAndLostOnesNamed) {
  ros::NodeHandle nh;
  FakeRecorder recorder(nh);
  ASSERT_TRUE(recorder.announce()) << "the collector never subscribed to the recorder's answers";
  MessageLog<ssosil_msgs::CollectionSummary> summary;
  summary.subscribe(nh, "/sim/collection_summary");
  const auto got = summary.waitFor(
      0, [](const auto&) { return true; }, 80.0);
  ASSERT_TRUE(got) << "no collection summary";
  EXPECT_EQ(got->recorded, 2u);
  EXPECT_EQ(got->retried, 2u);
  EXPECT_EQ(got->failed, 1u);
  ASSERT_EQ(got->retried_episodes.size(), 2u);
  EXPECT_EQ(got->retried_episodes[0],
            "task 0 seed 40: 2 attempts (the recorder dropped it incomplete)");
  EXPECT_EQ(got->retried_episodes[1], "task 2 seed 42: 2 attempts (not recorded within 3 s)");
  ASSERT_EQ(got->failed_episodes.size(), 1u);
  EXPECT_EQ(got->failed_episodes[0],
            "task 1 seed 41: the recorder dropped it incomplete, 3 attempts");
  EXPECT_EQ(recorder.attempts(0), 2);
  EXPECT_EQ(recorder.attempts(1), 3);
  EXPECT_EQ(recorder.attempts(2), 2);
}

TEST(CollectorRetry, WaitsForTheAnswersLinksAfterRecorderReady) {
  ros::NodeHandle nh;
  FakeRecorder recorder(nh, /*drops=*/false);
  MessageLog<ssosil_msgs::CollectionSummary> summary;
  summary.subscribe(nh, "/sim/collection_summary");
  recorder.announceBeforeLinks(2.0);
  const auto got = summary.waitFor(
      0, [](const auto&) { return true; }, 60.0);
  ASSERT_TRUE(got) << "no collection summary";
  EXPECT_EQ(got->recorded, 3u);
  EXPECT_EQ(got->retried, 0u) << "an answer was lost: the collector did not wait for its links";
  EXPECT_EQ(got->failed, 0u);
  for (int task : {0, 1, 2}) EXPECT_EQ(recorder.attempts(task), 1) << "task " << task;
}

}  // namespace

int main(int argc, char** argv) {
  return ssosil_testing::runNodeTests(argc, argv, "test_collector_retry");
}
