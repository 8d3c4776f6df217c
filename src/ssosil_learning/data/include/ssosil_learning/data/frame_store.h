#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ssosil_learning {

class DemoDataset;

// The dataset's frames at the side the network sees (uint8 HWC rgb, square). At the
// dataset's own size it borrows the dataset's buffer; otherwise it keeps one resized copy
// (INTER_AREA), made once, so batches never resize. The dataset must outlive the store.
class FrameStore {
 public:
  // image_size 0 = the dataset's size (which must then be square). Throws ConfigError.
  FrameStore(const DemoDataset& dataset, int image_size);

  const DemoDataset& dataset() const { return dataset_; }
  int size() const { return size_; }
  std::size_t frameBytes() const { return static_cast<std::size_t>(size_) * size_ * 3; }
  const std::uint8_t* frame(std::size_t episode, int t) const;
  bool resized() const { return !resized_.empty(); }

 private:
  const DemoDataset& dataset_;
  int size_ = 0;
  std::vector<std::uint8_t> resized_;
};

// Index of the first frame whose bottom `status_rows` rows differ from frame 0's (pinpad:
// the first pad press shows in the status bar), or the last frame if they never change.
int firstStatusChange(const DemoDataset& dataset, std::size_t episode, int status_rows);

}  // namespace ssosil_learning
