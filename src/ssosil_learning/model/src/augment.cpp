#include "ssosil_learning/model/augment.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace ssosil_learning {

Augmenter::Augmenter(const AugmentConfig& config) : config_(config) { config_.validate(); }

AugmentParams Augmenter::sample(std::mt19937& rng) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> scale(config_.crop_scale_min, config_.crop_scale_max);
  std::uniform_real_distribution<double> log_ratio(std::log(config_.crop_ratio_min),
                                                   std::log(config_.crop_ratio_max));
  AugmentParams p;
  // As torchvision's RandomResizedCrop: draw area and aspect ratio, retry when the crop
  // does not fit, fall back to the whole image.
  for (int attempt = 0; attempt < 10; ++attempt) {
    const double area = scale(rng);
    const double ratio = std::exp(log_ratio(rng));
    const double w = std::sqrt(area * ratio);
    const double h = std::sqrt(area / ratio);
    if (w <= 1.0 && h <= 1.0) {
      p.width = w;
      p.height = h;
      p.x = unit(rng) * (1.0 - w);
      p.y = unit(rng) * (1.0 - h);
      break;
    }
  }
  p.hflip = unit(rng) < config_.hflip_prob;
  p.vflip = unit(rng) < config_.vflip_prob;
  // Drawn only with noise on, so views without it keep their earlier draws.
  if (config_.noise_std > 0) p.noise_seed = (static_cast<std::uint64_t>(rng()) << 32) | rng();
  return p;
}

void Augmenter::apply(const AugmentParams& p, const std::uint8_t* src, std::uint8_t* dst,
                      int size) const {
  const cv::Mat in(size, size, CV_8UC3, const_cast<std::uint8_t*>(src));
  cv::Mat out(size, size, CV_8UC3, dst);
  const int x0 = std::clamp(static_cast<int>(std::lround(p.x * size)), 0, size - 1);
  const int y0 = std::clamp(static_cast<int>(std::lround(p.y * size)), 0, size - 1);
  const int w = std::clamp(static_cast<int>(std::lround(p.width * size)), 1, size - x0);
  const int h = std::clamp(static_cast<int>(std::lround(p.height * size)), 1, size - y0);
  cv::resize(in(cv::Rect(x0, y0, w, h)), out, out.size(), 0, 0, cv::INTER_LINEAR);
  if (p.hflip && p.vflip) {
    cv::flip(out, out, -1);
  } else if (p.hflip) {
    cv::flip(out, out, 1);
  } else if (p.vflip) {
    cv::flip(out, out, 0);
  }
  if (config_.noise_std > 0) {
    // Every frame of the view gets the same noise: the view stays one consistent episode.
    cv::Mat noise(size, size, CV_32FC3);
    cv::RNG rng(p.noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0.0), cv::Scalar::all(config_.noise_std));
    cv::Mat sum;
    out.convertTo(sum, CV_32FC3);
    sum += noise;
    sum.convertTo(out, CV_8UC3);  // saturates to [0, 255]
  }
}

}  // namespace ssosil_learning
