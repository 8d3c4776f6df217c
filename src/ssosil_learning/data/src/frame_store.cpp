#include "ssosil_learning/data/frame_store.h"

#include <opencv2/imgproc.hpp>

#include <cstring>
#include <string>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

FrameStore::FrameStore(const DemoDataset& dataset, int image_size) : dataset_(dataset) {
  const int w = dataset.imageWidth();
  const int h = dataset.imageHeight();
  if (image_size == 0) {
    if (w != h)
      throw ConfigError("model.image_size: must be set for non-square " + std::to_string(w) + "x" +
                        std::to_string(h) + " images");
    size_ = w;
    return;
  }
  size_ = image_size;
  if (image_size == w && image_size == h) return;
  resized_.resize(dataset.totalFrames() * frameBytes());
  for (std::size_t e = 0; e < dataset.numEpisodes(); ++e) {
    const DemoEpisode& ep = dataset.episode(e);
    for (int t = 0; t < ep.num_frames; ++t) {
      const cv::Mat in(h, w, CV_8UC3, const_cast<std::uint8_t*>(dataset.frame(e, t)));
      cv::Mat out(size_, size_, CV_8UC3, resized_.data() + (ep.first_frame + t) * frameBytes());
      cv::resize(in, out, out.size(), 0, 0, cv::INTER_AREA);
    }
  }
}

const std::uint8_t* FrameStore::frame(std::size_t episode, int t) const {
  if (resized_.empty()) return dataset_.frame(episode, t);
  return resized_.data() + (dataset_.episode(episode).first_frame + t) * frameBytes();
}

int firstStatusChange(const DemoDataset& dataset, std::size_t episode, int status_rows) {
  const int n = dataset.episode(episode).num_frames;
  if (status_rows <= 0) return n - 1;
  const std::size_t row_bytes = static_cast<std::size_t>(dataset.imageWidth()) * 3;
  const std::size_t offset = (dataset.imageHeight() - status_rows) * row_bytes;
  const std::size_t bytes = status_rows * row_bytes;
  const std::uint8_t* first = dataset.frame(episode, 0) + offset;
  for (int t = 1; t < n; ++t)
    if (std::memcmp(first, dataset.frame(episode, t) + offset, bytes) != 0) return t;
  return n - 1;
}

}  // namespace ssosil_learning
