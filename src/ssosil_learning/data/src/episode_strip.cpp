#include "ssosil_learning/data/episode_strip.h"

#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

void writeEpisodeStrip(const DemoDataset& dataset, std::size_t episode, const std::string& path,
                       const EpisodeStripOptions& options) {
  if (options.scale < 1 || options.scale > 64) throw ConfigError("scale must be in 1..64");
  if (options.every < 1) throw ConfigError("every must be at least 1");
  if (options.gap < 0) throw ConfigError("gap must not be negative");
  if (episode >= dataset.numEpisodes())
    throw DataError("episode " + std::to_string(episode) + " not in the dataset");
  const DemoEpisode& ep = dataset.episode(episode);

  std::vector<int> picked;
  for (int t = 0; t < ep.num_frames; t += options.every) picked.push_back(t);
  if (picked.back() != ep.num_frames - 1) picked.push_back(ep.num_frames - 1);

  const int w = dataset.imageWidth() * options.scale;
  const int h = dataset.imageHeight() * options.scale;
  const int n = static_cast<int>(picked.size());
  cv::Mat strip(h, n * w + (n - 1) * options.gap, CV_8UC3, cv::Scalar(128, 128, 128));
  for (int k = 0; k < n; ++k) {
    // The dataset holds rgb8; OpenCV writes BGR.
    const cv::Mat rgb(dataset.imageHeight(), dataset.imageWidth(), CV_8UC3,
                      const_cast<std::uint8_t*>(dataset.frame(episode, picked[k])));
    cv::Mat bgr, big;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    cv::resize(bgr, big, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);
    big.copyTo(strip(cv::Rect(k * (w + options.gap), 0, w, h)));
  }
  bool ok = false;
  try {
    ok = cv::imwrite(path, strip);
  } catch (const cv::Exception& e) {
    throw DataError(path + ": cannot write image: " + e.what());
  }
  if (!ok) throw DataError(path + ": cannot write image");
}

}  // namespace ssosil_learning
