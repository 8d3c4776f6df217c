#include "ssosil_sim/collection.h"

#include <cstdio>
#include <sstream>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {
namespace {

std::string label(const CollectionEpisode& e) {
  return "task " + std::to_string(e.task) + " seed " + std::to_string(e.seed);
}

}  // namespace

std::vector<int> parseTaskList(const std::string& spec, int num_tasks) {
  std::vector<int> tasks;
  if (spec == "all") {
    if (num_tasks <= 0) throw ConfigError("tasks 'all' but the env has no tasks");
    for (int t = 0; t < num_tasks; ++t) tasks.push_back(t);
    return tasks;
  }
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    int task = -1;
    try {
      task = std::stoi(item, &used);
    } catch (const std::exception&) {
    }
    if (used != item.size() || task < 0)
      throw ConfigError("tasks: '" + item + "' is not a task id");
    tasks.push_back(task);
  }
  if (tasks.empty()) throw ConfigError("tasks: '" + spec + "' names no task");
  return tasks;
}

CollectionPlan planCollection(const std::vector<int>& tasks, int episodes_per_task,
                              std::uint32_t first_seed, int worker, int workers,
                              const std::set<std::pair<int, std::uint32_t>>& recorded) {
  CollectionPlan plan;
  std::uint32_t index = 0;
  for (int task : tasks) {
    for (int e = 0; e < episodes_per_task; ++e, ++index) {
      if (static_cast<int>(index % static_cast<std::uint32_t>(workers)) != worker) continue;
      const CollectionEpisode episode{task, first_seed + index};
      if (recorded.count({episode.task, episode.seed}))
        ++plan.already_recorded;
      else
        plan.episodes.push_back(episode);
    }
  }
  return plan;
}

CollectionTally runCollection(const CollectionPlan& plan, int max_attempts, double timeout_s,
                              CollectionPort& port) {
  CollectionTally tally;
  for (std::size_t i = 0; i < plan.episodes.size(); ++i) {
    const CollectionEpisode& e = plan.episodes[i];
    std::string why;
    bool done = false;
    for (int attempt = 1; attempt <= max_attempts; ++attempt) {
      const AttemptOutcome out = port.attempt(e, timeout_s);
      if (out.result == AttemptOutcome::STOPPED) return tally;
      if (out.result == AttemptOutcome::RECORDED) {
        ++tally.recorded;
        tally.demo_successes += out.success ? 1 : 0;
        tally.steps += out.steps;
        if (attempt > 1) {
          ++tally.retried;
          tally.retried_episodes.push_back(label(e) + ": " + std::to_string(attempt) +
                                           " attempts (" + why + ")");
        }
        done = true;
        break;
      }
      char timeout[64];
      std::snprintf(timeout, sizeof(timeout), "not recorded within %.0f s", timeout_s);
      why = out.result == AttemptOutcome::DROPPED ? "the recorder dropped it incomplete" : timeout;
      port.warn(label(e) + " attempt " + std::to_string(attempt) + " of " +
                std::to_string(max_attempts) + ": " + why);
    }
    if (!done) {
      ++tally.failed;
      tally.failed_episodes.push_back(label(e) + ": " + why + ", " + std::to_string(max_attempts) +
                                      " attempts");
    }
    if (i + 1 == plan.episodes.size() || plan.episodes[i + 1].task != e.task)
      port.taskDone(e.task, tally.recorded);
  }
  return tally;
}

std::string describeCollection(const CollectionTally& t, const CollectionPlan& plan, double seconds,
                               bool recorder) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%u episodes %s (%u successful demos), %zu already recorded, %u retried, %u "
                "failed, %llu steps, %.2f s, %.1f episodes/s, %.0f steps/s",
                t.recorded, recorder ? "recorded" : "run", t.demo_successes,
                static_cast<std::size_t>(plan.already_recorded), t.retried, t.failed,
                static_cast<unsigned long long>(t.steps), seconds, t.recorded / seconds,
                t.steps / seconds);
  return buf;
}

}  // namespace ssosil_sim
