#pragma once

#include <cstdint>
#include <random>

#include "ssosil_learning/config/experiment_config.h"

namespace ssosil_learning {

// One draw of the view augmentation; every frame of one demo view shares it, so the view
// stays a consistent episode.
struct AugmentParams {
  double x = 0, y = 0, width = 1, height = 1;  // crop, as shares of the image side
  bool hflip = false;
  bool vflip = false;
  std::uint64_t noise_seed = 0;  // the view's pixel noise (config noise_std)
};

// Random resized crop (back to the image size), random horizontal and vertical flips and
// additive Gaussian pixel noise, with OpenCV. Seeded through the generator the caller passes.
class Augmenter {
 public:
  explicit Augmenter(const AugmentConfig& config);

  AugmentParams sample(std::mt19937& rng) const;
  // src and dst: size x size x 3 uint8; may not alias.
  void apply(const AugmentParams& params, const std::uint8_t* src, std::uint8_t* dst,
             int size) const;

 private:
  AugmentConfig config_;
};

}  // namespace ssosil_learning
