// Pipeline::Impl's TR evaluations: on the labelled validation demos, and ground truth's tasks.
#include "pipeline_impl.h"

#include <filesystem>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/eval/retrieval_report.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

// The validation demos' tasks by episode (-1 elsewhere): labels the user gave, not the
// evaluation's ground truth.
std::vector<int> Pipeline::Impl::validationTasks() const {
  std::vector<int> tasks(dataset->numEpisodes(), -1);
  for (const auto& v : labels.validation) {
    const long e = dataset->findEpisode(v.file);
    if (e >= 0) tasks[static_cast<std::size_t>(e)] = v.task_id;
  }
  return tasks;
}

double Pipeline::Impl::validationTr(const PhaseResult& phase) const {
  if (labels.validation.size() < 2 || phase.checkpoint.empty()) return -1.0;
  const EncoderScores s =
      evaluateEncoder(phase.checkpoint, *dataset, validationTasks(), {1}, {}, base.threads);
  if (s.tr_scores.empty()) return -1.0;
  log(phase.phase + ": TR@1 among the " + std::to_string(s.episodes.size()) + " validation demos " +
      formatDouble(s.tr_scores.front().second));
  return s.tr_scores.front().second;
}

const std::vector<int>& Pipeline::Impl::evaluationTasks() {
  if (true_tasks) return *true_tasks;
  true_tasks.emplace();
  try {
    if (hooks.true_tasks)
      *true_tasks = hooks.true_tasks(*dataset);
    else if (!dataset->dir().empty())
      *true_tasks = readTrueTasks(*dataset);
    if (!true_tasks->empty() && true_tasks->size() != dataset->numEpisodes()) true_tasks->clear();
  } catch (const std::exception& e) {
    log(std::string("pipeline: no ground truth (") + e.what() + "): TR scores are skipped");
    true_tasks->clear();
  }
  return *true_tasks;
}

}  // namespace ssosil_learning
