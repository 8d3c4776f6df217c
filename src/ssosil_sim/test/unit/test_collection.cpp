// The collection core: which episodes each worker runs, and the retries of one the
// recorder did not write, driven through a scripted port.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ssosil_sim/collection.h"
#include "ssosil_sim/errors.h"

namespace ssosil_sim {
namespace {

TEST(Collection, TaskListsAreAllOrIdsAndAnythingElseIsRefused) {
  EXPECT_EQ(parseTaskList("all", 3), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(parseTaskList("2,0", 3), (std::vector<int>{2, 0}));
  EXPECT_EQ(parseTaskList("7", 0), (std::vector<int>{7}));  // ids need no task count
  for (const std::string bad : {"1,x", "-1", "", "3 ", "1,,2"}) {
    try {
      parseTaskList(bad, 3);
      FAIL() << "'" << bad << "' accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("tasks"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parseTaskList("all", 0), ConfigError);  // the sim said no task count
}

TEST(Collection, WorkersShareTheSerialRunsEpisodesWithItsSeeds) {
  const std::vector<int> tasks{4, 1};
  const CollectionPlan serial = planCollection(tasks, 3, 100, 0, 1);
  const std::vector<CollectionEpisode> expected{{4, 100}, {4, 101}, {4, 102},
                                                {1, 103}, {1, 104}, {1, 105}};
  EXPECT_EQ(serial.episodes, expected);
  EXPECT_EQ(serial.already_recorded, 0u);

  std::vector<CollectionEpisode> all;
  for (int w = 0; w < 4; ++w) {
    const CollectionPlan share = planCollection(tasks, 3, 100, w, 4);
    for (const CollectionEpisode& e : share.episodes)
      EXPECT_EQ((e.seed - 100) % 4, static_cast<std::uint32_t>(w)) << e.seed;
    all.insert(all.end(), share.episodes.begin(), share.episodes.end());
  }
  auto bySeed = [](const CollectionEpisode& a, const CollectionEpisode& b) {
    return a.seed < b.seed;
  };
  std::sort(all.begin(), all.end(), bySeed);
  EXPECT_EQ(all, expected);  // each episode once, in exactly one worker's share

  // A relaunch skips what the directory holds; another task's seed is not this one's.
  const CollectionPlan rest = planCollection(tasks, 3, 100, 0, 1, {{4, 101}, {1, 104}, {9, 100}});
  EXPECT_EQ(rest.episodes,
            (std::vector<CollectionEpisode>{{4, 100}, {4, 102}, {1, 103}, {1, 105}}));
  EXPECT_EQ(rest.already_recorded, 2u);
}

// Answers each attempt with the next scripted outcome of its episode.
class ScriptedPort : public CollectionPort {
 public:
  std::map<std::uint32_t, std::deque<AttemptOutcome>> script;  // by seed
  std::vector<std::uint32_t> attempts;                         // seeds, in order
  std::vector<std::string> warnings;
  std::vector<std::pair<int, std::uint32_t>> tasks_done;

  AttemptOutcome attempt(const CollectionEpisode& e, double timeout_s) override {
    EXPECT_EQ(timeout_s, 30.0);
    attempts.push_back(e.seed);
    std::deque<AttemptOutcome>& left = script[e.seed];
    if (left.empty()) return {AttemptOutcome::RECORDED, true, 5};
    const AttemptOutcome out = left.front();
    left.pop_front();
    return out;
  }
  void warn(const std::string& text) override { warnings.push_back(text); }
  void taskDone(int task, std::uint32_t recorded) override {
    tasks_done.push_back({task, recorded});
  }
};

TEST(Collection, AnEpisodeNotRecordedRunsAgainUpToItsAttempts) {
  const CollectionPlan plan = planCollection({0, 1}, 2, 0, 0, 1);  // seeds 0, 1 | 2, 3
  ScriptedPort port;
  port.script[1] = {{AttemptOutcome::DROPPED},
                    {AttemptOutcome::TIMED_OUT},
                    {AttemptOutcome::RECORDED, false, 50}};
  port.script[2] = {
      {AttemptOutcome::DROPPED}, {AttemptOutcome::DROPPED}, {AttemptOutcome::DROPPED}};
  const CollectionTally t = runCollection(plan, 3, 30.0, port);

  EXPECT_EQ(port.attempts, (std::vector<std::uint32_t>{0, 1, 1, 1, 2, 2, 2, 3}));
  EXPECT_EQ(t.recorded, 3u);
  EXPECT_EQ(t.demo_successes, 2u);  // seed 1's demonstrator did not succeed
  EXPECT_EQ(t.steps, 5u + 50u + 5u);
  EXPECT_EQ(t.retried, 1u);
  EXPECT_EQ(t.retried_episodes,
            (std::vector<std::string>{"task 0 seed 1: 3 attempts (not recorded within 30 s)"}));
  EXPECT_EQ(t.failed, 1u);
  EXPECT_EQ(
      t.failed_episodes,
      (std::vector<std::string>{"task 1 seed 2: the recorder dropped it incomplete, 3 attempts"}));
  EXPECT_EQ(port.warnings.size(), 5u);
  EXPECT_EQ(port.warnings[0], "task 0 seed 1 attempt 1 of 3: the recorder dropped it incomplete");
  EXPECT_EQ(port.tasks_done, (std::vector<std::pair<int, std::uint32_t>>{{0, 2}, {1, 3}}));
  EXPECT_EQ(describeCollection(t, plan, 2.0, true),
            "3 episodes recorded (2 successful demos), 0 already recorded, 1 retried, 1 failed, "
            "60 steps, 2.00 s, 1.5 episodes/s, 30 steps/s");
}

TEST(Collection, ShutdownStopsAtOnce) {
  const CollectionPlan plan = planCollection({0}, 4, 0, 0, 1);
  ScriptedPort port;
  port.script[1] = {{AttemptOutcome::STOPPED}};
  const CollectionTally t = runCollection(plan, 3, 30.0, port);
  EXPECT_EQ(port.attempts, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(t.recorded, 1u);
  EXPECT_EQ(t.failed, 0u);  // stopped, not lost
  EXPECT_TRUE(port.tasks_done.empty());
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
