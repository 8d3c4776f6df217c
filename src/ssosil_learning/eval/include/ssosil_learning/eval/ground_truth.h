#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ssosil_learning {

class DemoDataset;

// Evaluation-only path to the true task of every dataset episode, read from each bag's
// episode info. Training code never calls this; the split tool (labelling), TR-score
// evaluation and closed-loop evaluation do.
std::vector<int> readTrueTasks(const DemoDataset& dataset);

// The whole episode info of one bag, for evaluation and dataset statistics. A bag without
// episode info has its EpisodeStatus topic's task, or task -1 (unknown) without one.
struct EpisodeTruth {
  int task_id = -1;
  std::string task_name;
  bool success = false;
  std::string source;  // who acted, e.g. "expert"; "rosbag record" for a bag without info
  std::string topics;  // a bag without episode info: the topics read
  bool taskKnown() const { return task_id >= 0; }
};

// One bag's, read as a bag given at run time is (its topics found by type); throws DataError
// naming the bag.
EpisodeTruth readBagTruth(const std::string& bag_path);

// One entry per dataset episode, in dataset order. Throws DataError naming the bag when one
// cannot be read (or the dataset was built in memory and has no bags).
std::vector<EpisodeTruth> readEpisodeTruth(const DemoDataset& dataset);

// The tasks of a dataset's env. The built-ins have their fixed counts (unnamed: labels keep
// ids); any other env, a scene file's, has one more than the largest task id its bags record,
// named as the bags name them.
struct DatasetTasks {
  int num_tasks = 0;
  std::vector<std::string> names;  // a scene env's: task i's name; empty for the built-ins
};
DatasetTasks datasetTasks(const DemoDataset& dataset, const std::vector<EpisodeTruth>& truth);

}  // namespace ssosil_learning
