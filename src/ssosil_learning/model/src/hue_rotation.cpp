#include "ssosil_learning/model/hue_rotation.h"

#include <cmath>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

torch::Tensor rotateHue(const torch::Tensor& frames, const torch::Tensor& angles) {
  if (frames.dim() != 4 || frames.size(1) % 3 != 0)
    throw LearningError("rotateHue: frames must be [N, 3 * k, S, S]");
  const int64_t n = frames.size(0), k = frames.size(1) / 3;
  if (angles.dim() != 1 || angles.size(0) != n)
    throw LearningError("rotateHue: one angle per frame row expected");
  if (n == 0) return frames;
  // Rodrigues' rotation about u = (1, 1, 1) / sqrt(3): M = cos I + sin [u]x + (1 - cos) u u^T.
  const auto opts = frames.options();
  const auto a = angles.to(opts).view({n, 1, 1});
  const auto cross =
      torch::tensor({0.f, -1.f, 1.f, 1.f, 0.f, -1.f, -1.f, 1.f, 0.f}, opts).view({1, 3, 3}) /
      std::sqrt(3.0);
  const auto eye = torch::eye(3, opts).unsqueeze(0);
  const auto m = torch::cos(a) * eye + torch::sin(a) * cross + (1 - torch::cos(a)) / 3.0;
  const auto x = frames.reshape({n, k, 3, -1}) - 0.5;
  return (torch::matmul(m.unsqueeze(1), x) + 0.5).clamp_(0.0, 1.0).reshape(frames.sizes());
}

std::vector<float> drawHueAngles(std::size_t groups, double share, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<float> angles(groups, 0.0f);
  for (auto& a : angles) {
    const bool rotate = unit(rng) < share;
    const double angle = 2.0 * M_PI * unit(rng);  // drawn either way: one draw per group
    if (rotate) a = static_cast<float>(angle);
  }
  return angles;
}

}  // namespace ssosil_learning
