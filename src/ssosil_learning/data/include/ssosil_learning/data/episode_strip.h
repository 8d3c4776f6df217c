#pragma once

#include <cstddef>
#include <string>

namespace ssosil_learning {

class DemoDataset;

struct EpisodeStripOptions {
  int scale = 4;  // each pixel becomes scale x scale (nearest neighbour)
  int every = 1;  // every N-th frame; the final frame is always included
  int gap = 1;    // grey columns between frames, in scaled pixels
};

// Writes the frames of one episode side by side as one image (PNG, or whatever format the
// extension names), for looking at a demo. Throws DataError / ConfigError.
void writeEpisodeStrip(const DemoDataset& dataset, std::size_t episode, const std::string& path,
                       const EpisodeStripOptions& options = {});

}  // namespace ssosil_learning
