#include "ssosil_learning/eval/success_interval.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ssosil_learning {

RateInterval wilsonInterval(int successes, int trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials)
    throw std::invalid_argument("wilsonInterval: " + std::to_string(successes) + " successes in " +
                                std::to_string(trials) + " trials");
  if (trials == 0) return {};
  const double n = trials, p = successes / n, z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // Exact ends at 0 of n and n of n (the formula gives them up to rounding).
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace ssosil_learning
