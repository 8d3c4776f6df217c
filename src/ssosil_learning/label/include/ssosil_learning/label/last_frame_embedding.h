#pragma once

#include <vector>

namespace ssosil_learning {

class DemoDataset;

// A label-free embedding, for a dataset without a trained encoder: each demo's last frame
// shrunk to side x side (area average), rgb in [0, 1], minus the dataset's mean. It groups
// demos by how their scene ends, a rough guide; a teacher's embedding groups them by task.
std::vector<float> lastFrameEmbedding(const DemoDataset& dataset, int side = 8);

}  // namespace ssosil_learning
