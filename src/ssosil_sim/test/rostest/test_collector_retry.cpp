// The collector records an episode the recorder dropped again, and says so: this test
// answers for the recorder (recorder_ready, episode_recorded, episode_dropped) and drops
// on purpose. Task 0 (seed 40) is dropped once, task 1 (seed 41) every time, task 2
// (seed 42) gets no answer at its first attempt (the collector's timeout).
#include <map>
#include <mutex>
#include <set>
#include <string>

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
  explicit FakeRecorder(ros::NodeHandle& nh) {
    recorded_ = nh.advertise<ssosil_msgs::EpisodeInfo>("/sim/episode_recorded", 10);
    dropped_ = nh.advertise<ssosil_msgs::EpisodeInfo>("/sim/episode_dropped", 10);
    ready_ = nh.advertise<ssosil_msgs::RecorderReady>("/sim/recorder_ready", 1, true);
    status_ = nh.subscribe("/sim/status", 100, &FakeRecorder::onStatus, this);
  }

  // Ready once the collector hears both answers (it starts at recorder_ready), so that no
  // answer is lost to a connection not yet made.
  bool announce() {
    if (!ssosil_testing::waitUntil(
            [&] { return recorded_.getNumSubscribers() > 0 && dropped_.getNumSubscribers() > 0; }))
      return false;
    ready_.publish(ssosil_msgs::RecorderReady());
    return true;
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
    const bool drop = (s->task_id == 0 && attempt == 1) || s->task_id == 1;
    const bool silent = s->task_id == 2 && attempt == 1;
    if (silent) return;
    (drop ? dropped_ : recorded_).publish(info);
  }

  std::mutex mutex_;
  std::map<int, int> attempts_;
  std::set<std::uint64_t> answered_;  // episodes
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

}  // namespace

int main(int argc, char** argv) {
  return ssosil_testing::runNodeTests(argc, argv, "test_collector_retry");
}
