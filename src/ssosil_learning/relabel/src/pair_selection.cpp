#include "ssosil_learning/relabel/pair_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

namespace {

// Dense class indices 0..C-1 for the labelled tasks, and back.
struct TaskIndex {
  std::vector<int> task_of_class;
  std::map<int, int> class_of_task;

  explicit TaskIndex(const std::vector<int>& row_tasks) {
    for (int t : row_tasks)
      if (t >= 0 && !class_of_task.count(t)) class_of_task[t] = 0;
    for (auto& [t, c] : class_of_task) {
      c = static_cast<int>(task_of_class.size());
      task_of_class.push_back(t);
    }
    if (task_of_class.empty()) throw DataError("pseudo-tasks need at least one labelled demo");
  }
  int classes() const { return static_cast<int>(task_of_class.size()); }
};

// Zhou et al.'s alpha: how much of each row's score comes from its neighbours rather than
// its own label; 0.99 is their setting.
constexpr double PROPAGATION_ALPHA = 0.99;
constexpr int PROPAGATION_ITERATIONS = 40;

}  // namespace

bool isPairSelection(const std::string& s) {
  return s == "knn" || s == "mutual" || s == "propagation" || s == "kmeans" || s == "self";
}

bool selectionUsesLabels(const std::string& s) { return s == "propagation" || s == "kmeans"; }

PseudoTasks propagateTasks(const KnnResult& graph, const std::vector<int>& row_tasks) {
  const std::size_t n = graph.num_items;
  if (row_tasks.size() != n) throw ConfigError("propagateTasks: one task per graph row expected");
  const TaskIndex index(row_tasks);
  const int c = index.classes();

  // Symmetric weights W = (A + A^T) / 2 with A_ij = exp(-d_ij / mean d).
  double mean_d = 0.0;
  std::size_t edges = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < graph.k; ++j)
      if (graph.neighbours(i)[j] >= 0) {
        mean_d += graph.distances[i * graph.k + j];
        ++edges;
      }
  mean_d = edges ? mean_d / edges : 1.0;
  if (mean_d <= 0) mean_d = 1.0;
  std::vector<std::vector<std::pair<std::size_t, double>>> adj(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < graph.k; ++j) {
      const std::int64_t b = graph.neighbours(i)[j];
      if (b < 0 || static_cast<std::size_t>(b) == i) continue;
      const double w = 0.5 * std::exp(-graph.distances[i * graph.k + j] / mean_d);
      adj[i].emplace_back(static_cast<std::size_t>(b), w);
      adj[static_cast<std::size_t>(b)].emplace_back(i, w);
    }
  std::vector<double> inv_sqrt_degree(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double d = 0.0;
    for (const auto& [b, w] : adj[i]) d += w;
    inv_sqrt_degree[i] = d > 0 ? 1.0 / std::sqrt(d) : 0.0;
  }

  // F <- alpha S F + (1 - alpha) Y, S = D^-1/2 W D^-1/2, from F = Y.
  std::vector<double> y(n * c, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (row_tasks[i] >= 0) y[i * c + index.class_of_task.at(row_tasks[i])] = 1.0;
  std::vector<double> f = y, next(n * c);
  for (int it = 0; it < PROPAGATION_ITERATIONS; ++it) {
    for (std::size_t i = 0; i < n; ++i) {
      double* out = next.data() + i * c;
      for (int k = 0; k < c; ++k) out[k] = (1.0 - PROPAGATION_ALPHA) * y[i * c + k];
      for (const auto& [b, w] : adj[i]) {
        const double s = PROPAGATION_ALPHA * w * inv_sqrt_degree[i] * inv_sqrt_degree[b];
        const double* fb = f.data() + b * c;
        for (int k = 0; k < c; ++k) out[k] += s * fb[k];
      }
    }
    f.swap(next);
  }

  // Class mass normalisation (Zhu et al., 2003): each task's scores are scaled to one total,
  // so a task with more labelled demos or a denser cluster does not absorb the rows between.
  for (int k = 0; k < c; ++k) {
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) total += f[i * c + k];
    if (total > 0)
      for (std::size_t i = 0; i < n; ++i) f[i * c + k] /= total;
  }

  PseudoTasks out;
  out.task.assign(n, -1);
  out.confidence.assign(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    if (row_tasks[i] >= 0) {
      out.task[i] = row_tasks[i];
      out.confidence[i] = 1.0f;
      continue;
    }
    const double* fi = f.data() + i * c;
    const int best = static_cast<int>(std::max_element(fi, fi + c) - fi);
    double sum = 0.0;
    for (int k = 0; k < c; ++k) sum += fi[k];
    if (sum <= 0) continue;  // no labelled demo reaches this row's component
    out.task[i] = index.task_of_class[best];
    out.confidence[i] = static_cast<float>(fi[best] / sum);
  }
  return out;
}

PseudoTasks seededKMeans(const std::vector<float>& z, int dim, const std::vector<int>& row_tasks,
                         int iterations) {
  if (dim <= 0 || z.size() != row_tasks.size() * static_cast<std::size_t>(dim))
    throw ConfigError("seededKMeans: embeddings are not rows x dim");
  const std::size_t n = row_tasks.size();
  const TaskIndex index(row_tasks);
  const int c = index.classes();
  std::vector<int> cls(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    if (row_tasks[i] >= 0) cls[i] = index.class_of_task.at(row_tasks[i]);

  std::vector<double> centroid(static_cast<std::size_t>(c) * dim);
  const auto update = [&] {
    std::vector<double> sum(centroid.size(), 0.0);
    std::vector<std::size_t> count(c, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (cls[i] < 0) continue;
      ++count[cls[i]];
      for (int d = 0; d < dim; ++d) sum[cls[i] * dim + d] += z[i * dim + d];
    }
    for (int k = 0; k < c; ++k)
      if (count[k])  // every class keeps its labelled rows, so none empties
        for (int d = 0; d < dim; ++d) centroid[k * dim + d] = sum[k * dim + d] / count[k];
  };
  std::vector<double> best_d(n), second_d(n);
  const auto assign = [&] {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
      int arg = -1;
      for (int k = 0; k < c; ++k) {
        double d = 0.0;
        for (int j = 0; j < dim; ++j) {
          const double diff = z[i * dim + j] - centroid[k * dim + j];
          d += diff * diff;
        }
        if (d < d1) {
          d2 = d1;
          d1 = d;
          arg = k;
        } else if (d < d2) {
          d2 = d;
        }
      }
      best_d[i] = d1;
      second_d[i] = d2;
      if (row_tasks[i] < 0 && cls[i] != arg) {
        cls[i] = arg;
        changed = true;
      }
    }
    return changed;
  };
  update();
  for (int it = 0; it < std::max(1, iterations); ++it) {
    if (!assign() && it > 0) break;
    update();
  }
  assign();

  PseudoTasks out;
  out.task.resize(n);
  out.confidence.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.task[i] = index.task_of_class[cls[i]];
    if (row_tasks[i] >= 0) {
      out.confidence[i] = 1.0f;
    } else {
      out.confidence[i] = std::isfinite(second_d[i]) && second_d[i] > 0
                              ? static_cast<float>(std::max(0.0, 1.0 - best_d[i] / second_d[i]))
                              : 1.0f;  // one class: nothing to confuse it with
    }
  }
  return out;
}

}  // namespace ssosil_learning
