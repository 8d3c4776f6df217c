#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "ssosil_learning/data/labels.h"

namespace ssosil_learning {

class DemoDataset;

// Self-training's hard pseudo-labels from clusters of an encoder's embedding: every cluster
// that holds labelled demos gives its unlabelled demos the task most of those labelled demos
// have (a tie: the smallest task id); a cluster without labelled demos labels none, so a task
// nobody labelled gets no pseudo-label. `cluster[i]` is row i's cluster, `row_tasks[i]` its
// task (-1: unlabelled). Returns per row the task it trains with: its own when labelled, the
// cluster's for an unlabelled row of a labelled cluster, -1 otherwise.
std::vector<int> clusterTasks(const std::vector<int>& cluster, const std::vector<int>& row_tasks);

// `labels` with each unlabelled demo that has a pseudo-task (`tasks[i]` >= 0 for
// `episodes[i]`, a dataset episode index) moved to the labelled section with it: the labels
// file a student of a pseudo-labelled round trains on. Validation and held-out sections are
// kept as they are. `episodes` and `tasks` have the same length.
LabelSet withPseudoLabels(const LabelSet& labels, const DemoDataset& dataset,
                          const std::vector<std::size_t>& episodes, const std::vector<int>& tasks);

}  // namespace ssosil_learning
