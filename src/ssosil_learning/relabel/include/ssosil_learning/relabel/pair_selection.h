#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace ssosil_learning {

struct KnnResult;

// Which of an unlabelled demo's nearest neighbours become its pseudo-pairs.
//   "knn":         all k nearest (the method as published);
//   "mutual":      only neighbours that also have the demo among their own k nearest;
//   "propagation": only neighbours with the same pseudo-task, the pseudo-tasks spread from
//                  the labelled demos over the kNN graph of every training demo;
//   "kmeans":      only neighbours in the same cluster of a k-means seeded with, and holding,
//                  the labelled demos of each task.
//   "self":        the demo with itself (hindsight: a demo shows the task it does), no
//                  neighbour at all; the kNN search still gives the TR scores.
// "propagation" and "kmeans" also drop demos whose pseudo-task is less certain than
// `min_confidence`.
constexpr const char* PAIR_SELECTION_NAMES = "'knn', 'mutual', 'propagation', 'kmeans' or 'self'";
bool isPairSelection(const std::string& selection);
// True for the selections that need the labelled demos' tasks.
bool selectionUsesLabels(const std::string& selection);

// A pseudo-task for every row: the labelled rows keep their own (confidence 1), the others
// get one of the labelled tasks and a confidence in [0, 1].
struct PseudoTasks {
  std::vector<int> task;
  std::vector<float> confidence;
};

// Label propagation (Zhou et al., "Learning with local and global consistency", 2004) over
// the symmetric kNN graph `graph` of all rows (row i's neighbours in graph.neighbours(i)),
// Gaussian weights with the mean neighbour distance as bandwidth. `row_tasks[i]` is row i's
// task, -1 when unlabelled. Confidence: the winning task's share of the propagated mass.
PseudoTasks propagateTasks(const KnnResult& graph, const std::vector<int>& row_tasks);

// Seeded and constrained k-means (Basu et al., 2002): one centroid per labelled task, started
// at the mean of its labelled rows; labelled rows stay in their task's cluster. Confidence:
// 1 - d1 / d2 of the two nearest centroids (squared L2), 0 when they tie.
PseudoTasks seededKMeans(const std::vector<float>& embeddings, int dim,
                         const std::vector<int>& row_tasks, int iterations = 20);

}  // namespace ssosil_learning
