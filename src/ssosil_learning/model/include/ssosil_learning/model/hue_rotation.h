#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <random>
#include <vector>

namespace ssosil_learning {

// Frames [N, 3 * k, S, S] (float in [0, 1], k stacked RGB frames) with row i rotated in hue
// by angles[i] radians about the grey axis, every frame of the row alike, then clamped to
// [0, 1]. Greys (a floor, walls, a white agent) are unchanged; a saturated colour moves
// round the colour wheel. angles: [N] float; 0 leaves a row as it is.
torch::Tensor rotateHue(const torch::Tensor& frames, const torch::Tensor& angles);

// One angle per group: 0 (the real colours) with probability 1 - share, else uniform in
// [0, 2 pi). Drawn in group order from `rng`.
std::vector<float> drawHueAngles(std::size_t groups, double share, std::mt19937& rng);

}  // namespace ssosil_learning
