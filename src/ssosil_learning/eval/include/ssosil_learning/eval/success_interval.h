#pragma once

namespace ssosil_learning {

// How sure a success rate is: a 95 % interval for the true rate behind `successes` of
// `trials` independent trials, Wilson's score interval. Unlike the normal approximation
// (rate ± 1.96 standard errors) it stays inside [0, 1] and keeps a width at 0 of n and
// n of n, the rates an evaluation most often reports.
struct RateInterval {
  double low = 0.0;
  double high = 1.0;  // 0 trials: nothing known
};

// The two-sided 95 % normal quantile.
constexpr double Z_95 = 1.959963984540054;

// Throws std::invalid_argument unless 0 <= successes <= trials.
RateInterval wilsonInterval(int successes, int trials, double z = Z_95);

}  // namespace ssosil_learning
