#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ssosil_learning {

struct EvalTrial;

// A rollout video of one evaluation trial: the conditioning demo on the left, the rollout
// on the right, frame by frame (the shorter one holds its last frame), each scaled up to at
// least 192 pixels high with its caption below. Written as WebM (VP8), which browsers play.
class RolloutVideo {
 public:
  // Frames are rgb8, width x height, row-major.
  RolloutVideo(int width, int height);

  // One frame of the conditioning demo, or of the rollout (copied). Without demo frames
  // the left panel stays dark ("no demo": the random policy).
  void addDemoFrame(const std::uint8_t* rgb);
  void addFrame(const std::uint8_t* rgb);
  int width() const { return width_; }
  int height() const { return height_; }
  int numRolloutFrames() const { return static_cast<int>(rollout_.size()); }
  int numDemoFrames() const { return static_cast<int>(demo_.size()); }
  // Frames the video will have: the longer of demo and rollout.
  int numFrames() const;

  // Writes `path` (a .webm file, its folder created) at `fps` frames per second, `caption`
  // under the rollout. Throws DataError naming the path when it cannot.
  void write(const std::string& path, const std::string& caption, double fps) const;

 private:
  int width_, height_;
  std::vector<std::vector<std::uint8_t>> demo_, rollout_;
};

// Which trials get a video: per group, the first `per_outcome` successful and the first
// `per_outcome` failed trials.
class VideoQuota {
 public:
  explicit VideoQuota(int per_outcome) : per_outcome_(per_outcome) {}
  // A trial of `group` may still be wanted (one of its outcomes has room): record its frames.
  bool open(const std::string& group) const;
  // The trial ended with `success`: true when its video is to be written (counted).
  bool take(const std::string& group, bool success);

 private:
  int per_outcome_;
  std::map<std::pair<std::string, bool>, int> taken_;
};

// "train_seed0_trial003_task04_success.webm": the group, seed, trial, task and outcome.
std::string videoFileName(const EvalTrial& trial, bool success);

}  // namespace ssosil_learning
