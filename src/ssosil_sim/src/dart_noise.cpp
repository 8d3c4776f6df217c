#include "ssosil_sim/dart_noise.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "detail/seeded_random.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/pin_pad_layout.h"

namespace ssosil_sim {

namespace {
// Keeps the noise stream apart from the expert's own, which is seeded by the same seed.
constexpr std::uint32_t NOISE_STREAM = 0x9E3779B9u;
}  // namespace

DartNoise::DartNoise(double level) : level_(level), rng_(0) {
  if (!std::isfinite(level) || level < 0.0 || level > 1.0) {
    char got[32];
    std::snprintf(got, sizeof(got), "%g", level);
    throw ConfigError(std::string("dart_noise must be in [0, 1], got ") + got);
  }
}

void DartNoise::reset(std::uint32_t seed) { rng_.seed(seed ^ NOISE_STREAM); }

Action DartNoise::perturb(const Action& clean) {
  if (!enabled()) return clean;
  Action out = clean;
  if (clean.type == ActionType::Continuous) {
    for (float& a : out.continuous) {
      const double noisy = a + level_ * detail::gaussian(rng_);
      a = static_cast<float>(std::clamp(noisy, -1.0, 1.0));
    }
  } else if (detail::uniform01(rng_) < level_) {
    out.discrete = detail::uniformInt(rng_, pin_pad::NUM_MOVES);
  }
  return out;
}

}  // namespace ssosil_sim
