#pragma once

// bench_ivf's embeddings: the synthetic Gaussian mixture and the samples shaped like a file's.

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssosil_learning {
namespace ivf_bench {

// `latent` > 0: the mixture lives in a latent space of that dimension, mapped to `dim` by a
// fixed random matrix (embeddings of a low intrinsic dimension, as an encoder's are).
inline std::vector<float> makeEmbeddings(std::size_t n, int dim, int clusters, double noise,
                                         int latent, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  const int space = latent > 0 ? latent : dim;
  std::vector<float> centres(static_cast<std::size_t>(std::max(clusters, 1)) * space, 0.0f);
  if (clusters > 0) {
    for (int c = 0; c < clusters; ++c) {
      double norm = 0;
      for (int d = 0; d < space; ++d) {
        centres[c * space + d] = normal(rng);
        norm += centres[c * space + d] * centres[c * space + d];
      }
      for (int d = 0; d < space; ++d) centres[c * space + d] /= static_cast<float>(std::sqrt(norm));
    }
  }
  std::vector<float> w;  // [dim x latent]
  if (latent > 0) {
    w.resize(static_cast<std::size_t>(dim) * latent);
    for (float& v : w) v = normal(rng);
  }
  std::uniform_int_distribution<int> pick(0, std::max(clusters, 1) - 1);
  const float sigma = clusters > 0 ? static_cast<float>(noise) : 1.0f;
  std::vector<float> x(n * dim), u(space);
  for (std::size_t i = 0; i < n; ++i) {
    const float* c = centres.data() + static_cast<std::size_t>(pick(rng)) * space;
    for (int d = 0; d < space; ++d) u[d] = c[d] + sigma * normal(rng);
    float* row = x.data() + i * dim;
    if (latent > 0) {
      for (int d = 0; d < dim; ++d) {
        float v = 0;
        for (int l = 0; l < latent; ++l) v += w[d * latent + l] * u[l];
        row[d] = v;
      }
    } else {
      std::copy(u.begin(), u.end(), row);
    }
    double norm = 0;
    for (int d = 0; d < dim; ++d) norm += row[d] * row[d];
    const float inv = static_cast<float>(1.0 / std::sqrt(norm));
    for (int d = 0; d < dim; ++d) row[d] *= inv;
  }
  return x;
}

// Rows of an embeddings.csv (z_* columns) grouped by its true_task column.
inline std::map<int, std::vector<std::vector<float>>> readEmbeddingsByTask(
    const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
    return out;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  int task_col = -1, z_first = -1, z_count = 0;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "true_task") task_col = static_cast<int>(c);
    if (header[c].rfind("z_", 0) == 0) {
      if (z_first < 0) z_first = static_cast<int>(c);
      ++z_count;
    }
  }
  if (task_col < 0 || z_count == 0)
    throw std::runtime_error(path + ": needs a true_task column and z_* columns");
  std::map<int, std::vector<std::vector<float>>> by_task;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    if (static_cast<int>(cells.size()) < z_first + z_count) continue;
    std::vector<float> z(z_count);
    for (int d = 0; d < z_count; ++d) z[d] = std::stof(cells[z_first + d]);
    by_task[std::stoi(cells[task_col])].push_back(std::move(z));
  }
  if (by_task.empty()) throw std::runtime_error(path + ": no embeddings");
  return by_task;
}

// n points: per task a Gaussian with the task's mean and covariance in `by_task`, mapped to
// `dim` by a random orthonormal [dim x d] matrix, each row normalised to unit length.
inline std::vector<float> sampleLike(const std::map<int, std::vector<std::vector<float>>>& by_task,
                                     std::size_t n, int dim, unsigned seed) {
  torch::manual_seed(seed);
  const int d = static_cast<int>(by_task.begin()->second.front().size());
  if (dim < d)
    throw std::runtime_error("--dim " + std::to_string(dim) + " is below the file's " +
                             std::to_string(d) + " embedding dimensions");
  const torch::Tensor q = std::get<0>(torch::linalg_qr(torch::randn({dim, d})));  // [dim x d]
  std::vector<torch::Tensor> parts;
  const std::size_t tasks = by_task.size();
  std::size_t made = 0, t = 0;
  for (const auto& entry : by_task) {
    const std::vector<std::vector<float>>& rows = entry.second;
    const std::size_t count = (n - made) / (tasks - t++);
    std::vector<float> flat;
    for (const std::vector<float>& r : rows) flat.insert(flat.end(), r.begin(), r.end());
    const torch::Tensor y = torch::from_blob(flat.data(), {static_cast<long>(rows.size()), d});
    const torch::Tensor mean = y.mean(0);
    const torch::Tensor centred = y - mean;
    const torch::Tensor cov =
        centred.t().matmul(centred) / std::max<long>(1, y.size(0) - 1) + 1e-6 * torch::eye(d);
    const torch::Tensor l = torch::linalg_cholesky(cov);
    parts.push_back(mean + torch::randn({static_cast<long>(count), d}).matmul(l.t()));
    made += count;
  }
  torch::Tensor x = torch::cat(parts).matmul(q.t());
  x = x / x.norm(2, 1, true);
  x = x.index_select(0, torch::randperm(x.size(0)));  // tasks interleaved, as in a dataset
  x = x.contiguous();
  return std::vector<float>(x.data_ptr<float>(), x.data_ptr<float>() + x.numel());
}

}  // namespace ivf_bench
}  // namespace ssosil_learning
