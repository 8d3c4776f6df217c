#include "ssosil_learning/label/last_frame_embedding.h"

#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

std::vector<float> lastFrameEmbedding(const DemoDataset& dataset, int side) {
  if (side < 1) throw ConfigError("lastFrameEmbedding: side must be >= 1");
  const std::size_t n = dataset.numEpisodes();
  const std::size_t dim = static_cast<std::size_t>(side) * side * 3;
  std::vector<float> out(n * dim);
  for (std::size_t e = 0; e < n; ++e) {
    const int last = dataset.episode(e).num_frames - 1;
    const cv::Mat frame(dataset.imageHeight(), dataset.imageWidth(), CV_8UC3,
                        const_cast<std::uint8_t*>(dataset.frame(e, last)));
    cv::Mat small;
    cv::resize(frame, small, cv::Size(side, side), 0, 0, cv::INTER_AREA);
    for (std::size_t j = 0; j < dim; ++j) out[e * dim + j] = small.data[j] / 255.0f;
  }
  std::vector<double> mean(dim, 0.0);
  for (std::size_t e = 0; e < n; ++e)
    for (std::size_t j = 0; j < dim; ++j) mean[j] += out[e * dim + j];
  for (std::size_t e = 0; e < n; ++e)
    for (std::size_t j = 0; j < dim; ++j) out[e * dim + j] -= static_cast<float>(mean[j] / n);
  return out;
}

}  // namespace ssosil_learning
