#pragma once
// The collection of a demo dataset without ROS: which episodes a worker runs (task-major,
// seeds counted across all tasks, so serial and parallel collection give the same seeds),
// skipping the ones already recorded, and the retries of an episode the recorder did not
// write. collector_node drives it through a CollectionPort (the sim's reset, the recorder's
// answers).

#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ssosil_sim {

struct CollectionEpisode {
  int task = 0;
  std::uint32_t seed = 0;
  bool operator==(const CollectionEpisode& o) const { return task == o.task && seed == o.seed; }
};

// The task ids of `spec`: "all" (0 .. num_tasks - 1) or a comma list; throws ConfigError.
std::vector<int> parseTaskList(const std::string& spec, int num_tasks);

struct CollectionPlan {
  std::vector<CollectionEpisode> episodes;  // to run, in order
  std::size_t already_recorded = 0;         // of this worker's share, skipped
};

// Worker `worker` of `workers` runs the episodes whose index in the serial run (task-major,
// `episodes_per_task` per task, seeds first_seed, first_seed + 1, ...) is `worker` modulo
// `workers`, except those `recorded` holds (task, seed).
CollectionPlan planCollection(const std::vector<int>& tasks, int episodes_per_task,
                              std::uint32_t first_seed, int worker, int workers,
                              const std::set<std::pair<int, std::uint32_t>>& recorded = {});

// One attempt at an episode, as the port saw it end.
struct AttemptOutcome {
  enum Result { RECORDED, DROPPED, TIMED_OUT, STOPPED } result = STOPPED;
  bool success = false;  // RECORDED: the demonstrator reached the goal
  std::uint32_t steps = 0;
};

class CollectionPort {
 public:
  virtual ~CollectionPort() = default;
  // Starts the episode (a reset with its task and seed) and waits until it is recorded,
  // dropped, `timeout_s` passed or the process stops. Throws for a reset that failed.
  virtual AttemptOutcome attempt(const CollectionEpisode& episode, double timeout_s) = 0;
  virtual void warn(const std::string& text) = 0;
  // After the plan's last episode of `task`.
  virtual void taskDone(int task, std::uint32_t recorded_so_far) = 0;
};

struct CollectionTally {
  std::uint32_t recorded = 0;
  std::uint32_t demo_successes = 0;  // recorded episodes whose demonstrator succeeded
  std::uint64_t steps = 0;
  std::uint32_t retried = 0;
  std::uint32_t failed = 0;
  std::vector<std::string> retried_episodes;  // "task 3 seed 7: 2 attempts (why)"
  std::vector<std::string> failed_episodes;   // "task 3 seed 7: why, 3 attempts"
};

// Runs the plan, each episode at most `max_attempts` times: an attempt dropped or timed out
// is run again with the same task and seed, which gives the same demo. Stops at the first
// STOPPED attempt.
CollectionTally runCollection(const CollectionPlan& plan, int max_attempts, double timeout_s,
                              CollectionPort& port);

// One line on what a run did: "40 episodes recorded (40 successful demos), 0 already
// recorded, 1 retried, 0 failed, 2000 steps, 12.00 s, 3.3 episodes/s, 167 steps/s"
// ("run" instead of "recorded" when no recorder writes them).
std::string describeCollection(const CollectionTally& tally, const CollectionPlan& plan,
                               double seconds, bool recorder);

}  // namespace ssosil_sim
