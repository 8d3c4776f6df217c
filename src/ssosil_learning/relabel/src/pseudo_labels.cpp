#include "ssosil_learning/relabel/pseudo_labels.h"

#include <algorithm>
#include <map>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

std::vector<int> clusterTasks(const std::vector<int>& cluster, const std::vector<int>& row_tasks) {
  if (cluster.size() != row_tasks.size())
    throw ConfigError("clusterTasks: one cluster per row expected");
  std::map<int, std::map<int, int>> votes;  // cluster -> task -> labelled rows
  for (std::size_t i = 0; i < cluster.size(); ++i)
    if (row_tasks[i] >= 0) ++votes[cluster[i]][row_tasks[i]];
  std::map<int, int> task_of_cluster;
  for (const auto& [c, tasks] : votes)  // map order: the smallest task wins a tie
    task_of_cluster[c] = std::max_element(tasks.begin(), tasks.end(), [](auto& a, auto& b) {
                           return a.second < b.second;
                         })->first;
  std::vector<int> out(row_tasks);
  for (std::size_t i = 0; i < cluster.size(); ++i) {
    if (out[i] >= 0) continue;
    const auto it = task_of_cluster.find(cluster[i]);
    if (it != task_of_cluster.end()) out[i] = it->second;
  }
  return out;
}

LabelSet withPseudoLabels(const LabelSet& labels, const DemoDataset& dataset,
                          const std::vector<std::size_t>& episodes, const std::vector<int>& tasks) {
  if (episodes.size() != tasks.size())
    throw ConfigError("withPseudoLabels: one task per episode expected");
  std::map<std::string, int> task_of_file;
  for (std::size_t i = 0; i < episodes.size(); ++i)
    if (tasks[i] >= 0) task_of_file[dataset.episode(episodes[i]).file] = tasks[i];
  LabelSet out = labels;
  out.unlabelled.clear();
  for (const std::string& f : labels.unlabelled) {
    const auto it = task_of_file.find(f);
    if (it == task_of_file.end())
      out.unlabelled.push_back(f);
    else
      out.labelled.push_back({f, it->second});
  }
  std::sort(out.labelled.begin(), out.labelled.end(),
            [](const LabelledDemo& a, const LabelledDemo& b) { return a.file < b.file; });
  return out;
}

}  // namespace ssosil_learning
