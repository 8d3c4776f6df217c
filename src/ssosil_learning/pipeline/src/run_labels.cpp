#include "ssosil_learning/pipeline/run_labels.h"

#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

std::string runLabelsFile(const RunLabels& r, const DemoDataset& dataset,
                          const std::function<bool()>& stopped,
                          const std::function<void(const std::string&)>& log) {
  if (!r.given.empty()) return r.given;
  const std::string path = (fs::path(r.run_dir) / RUN_LABELS_FILE).string();
  if (r.rank > 0) {  // worker 0 makes the split; the others read it
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(r.timeout_s));
    while (!fs::exists(path) && std::chrono::steady_clock::now() < deadline && !stopped())
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (!fs::exists(path))
      throw ConfigError("worker " + std::to_string(r.rank) + ": no " + path +
                        " from worker 0 within " + std::to_string(r.timeout_s) + " s");
    return path;
  }
  if (fs::exists(path)) return path;  // made by an earlier, resumed run
  const std::vector<EpisodeTruth> truth = readEpisodeTruth(dataset);
  std::vector<int> true_tasks;
  for (const EpisodeTruth& t : truth) true_tasks.push_back(t.task_id);
  const DatasetTasks env_tasks = datasetTasks(dataset, truth);
  LabelSet labels = makeSplit(dataset, true_tasks, env_tasks.num_tasks, r.split);
  labels.task_names = env_tasks.names;  // a scene env's tasks go by name
  fs::create_directories(r.run_dir);
  labels.save(path);
  log("split " + std::to_string(labels.labelled.size()) + " labelled, " +
      std::to_string(labels.unlabelled.size()) + " unlabelled, " +
      std::to_string(labels.validation.size()) + " validation, " +
      std::to_string(labels.held_out.size()) + " held-out demos -> " + path);
  return path;
}

}  // namespace ssosil_learning
