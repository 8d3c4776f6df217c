#pragma once

// Embedding only what the encoder reads. Embedder::embed prepares (resizes) every frame of the
// dataset it is given, while a "final_frame" demo encoder reads only the last frame_stack
// frames of each demo: for 8000 pointmass demos that is 408k frames resized for 16k used
// (seconds of a 10 s relabel budget on 2 cores). Embedding through a small dataset of just
// those frames gives bit-identical z (each frame is resized on its own); other encoders read
// every frame and use the dataset as it is. Private to the core.

#include <cstddef>
#include <vector>

namespace ssosil_learning {

class DemoDataset;
class Embedder;

namespace detail {

// z of `episodes` (all if empty) of `dataset`, as embedder.embed(dataset, episodes) returns.
std::vector<float> embedEpisodesOf(const Embedder& embedder, const DemoDataset& dataset,
                                   const std::vector<std::size_t>& episodes);

}  // namespace detail
}  // namespace ssosil_learning
