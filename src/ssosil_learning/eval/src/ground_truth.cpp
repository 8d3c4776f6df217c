#include "ssosil_learning/eval/ground_truth.h"

#include <algorithm>
#include <exception>
#include <filesystem>

#include "ssosil_learning/data/bag_reader.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace {

EpisodeTruth readTruth(detail::BagReader& reader, const std::string& path,
                       const detail::TopicChoice& choice) {
  detail::EpisodeInfoFields info;
  try {
    info = reader.readEpisodeInfo(path, choice);
  } catch (const std::exception& e) {
    throw DataError(path + ": cannot read episode info: " + e.what());
  }
  EpisodeTruth t;
  t.task_id = info.task_id;
  t.task_name = info.task_name;
  t.success = info.success;
  t.source = info.source;
  t.topics = info.topics;
  return t;
}

}  // namespace

EpisodeTruth readBagTruth(const std::string& bag_path) {
  detail::BagReader reader;
  return readTruth(reader, bag_path, {});
}

std::vector<EpisodeTruth> readEpisodeTruth(const DemoDataset& dataset) {
  if (dataset.dir().empty() && dataset.numEpisodes() > 0)
    throw DataError("readEpisodeTruth: the dataset has no directory (built in memory)");
  std::vector<EpisodeTruth> out;
  out.reserve(dataset.numEpisodes());
  detail::BagReader reader;
  for (const DemoEpisode& ep : dataset.episodes()) {
    const std::string path = (std::filesystem::path(dataset.dir()) / ep.file).string();
    out.push_back(readTruth(
        reader, path, {dataset.topics().image, dataset.topics().action, dataset.topics().command}));
  }
  return out;
}

std::vector<int> readTrueTasks(const DemoDataset& dataset) {
  std::vector<int> tasks;
  tasks.reserve(dataset.numEpisodes());
  for (const EpisodeTruth& t : readEpisodeTruth(dataset)) tasks.push_back(t.task_id);
  return tasks;
}

DatasetTasks datasetTasks(const DemoDataset& dataset, const std::vector<EpisodeTruth>& truth) {
  DatasetTasks out;
  if ((out.num_tasks = builtInNumTasks(dataset.env())) > 0) return out;
  for (const EpisodeTruth& t : truth) out.num_tasks = std::max(out.num_tasks, t.task_id + 1);
  out.names.assign(static_cast<std::size_t>(out.num_tasks), "");
  for (const EpisodeTruth& t : truth) {
    if (!t.taskKnown()) continue;
    std::string& name = out.names[static_cast<std::size_t>(t.task_id)];
    if (name.empty()) name = t.task_name;
    if (name != t.task_name)
      throw DataError(dataset.dir() + ": task " + std::to_string(t.task_id) + " is named '" + name +
                      "' and '" + t.task_name + "' by different bags");
  }
  for (std::size_t i = 0; i < out.names.size(); ++i)
    if (out.names[i].empty()) out.names[i] = "task_" + std::to_string(i);  // no demo of it
  return out;
}

}  // namespace ssosil_learning
