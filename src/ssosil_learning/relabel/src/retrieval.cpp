#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

std::vector<double> retrievalScores(const std::vector<float>& embeddings, int dim,
                                    const std::vector<int>& tasks, const std::vector<int>& ks) {
  if (dim <= 0 || embeddings.size() != tasks.size() * static_cast<std::size_t>(dim))
    throw LearningError("retrieval: embeddings are not tasks.size() x dim");
  std::vector<std::size_t> items;
  for (std::size_t i = 0; i < tasks.size(); ++i)
    if (tasks[i] >= 0) items.push_back(i);
  std::vector<double> scores(ks.size(), 0.0);
  const std::size_t n = items.size();
  if (n < 2) return scores;
  int k_max = 0;
  for (int k : ks) {
    if (k < 1) throw LearningError("retrieval: k must be >= 1");
    k_max = std::max(k_max, k);
  }
  const std::size_t kk = std::min<std::size_t>(k_max, n - 1);

  std::vector<std::pair<float, std::size_t>> dist(n - 1);
  for (std::size_t qi = 0; qi < n; ++qi) {
    const float* q = embeddings.data() + items[qi] * dim;
    std::size_t m = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == qi) continue;  // self excluded
      const float* x = embeddings.data() + items[j] * dim;
      float d = 0.0f;
      for (int c = 0; c < dim; ++c) d += (q[c] - x[c]) * (q[c] - x[c]);
      dist[m++] = {d, j};  // ties broken by index: deterministic
    }
    std::partial_sort(dist.begin(), dist.begin() + kk, dist.end());
    const int task = tasks[items[qi]];
    std::vector<int> hits_upto(kk + 1, 0);  // same-task count among the first i neighbours
    for (std::size_t i = 0; i < kk; ++i)
      hits_upto[i + 1] = hits_upto[i] + (tasks[items[dist[i].second]] == task ? 1 : 0);
    for (std::size_t s = 0; s < ks.size(); ++s) {
      const std::size_t k = std::min<std::size_t>(ks[s], kk);
      scores[s] += static_cast<double>(hits_upto[k]) / k;
    }
  }
  for (double& s : scores) s /= n;
  return scores;
}

double retrievalScore(const std::vector<float>& embeddings, int dim, const std::vector<int>& tasks,
                      int k) {
  return retrievalScores(embeddings, dim, tasks, {k})[0];
}

}  // namespace ssosil_learning
