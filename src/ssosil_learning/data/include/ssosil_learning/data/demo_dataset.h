#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ssosil_learning/data/robot_config.h"

namespace ssosil_learning {

// One demo episode as training code sees it: no task. The true task lives only in the
// bag's episode info and is read by the evaluation-only path (eval/ground_truth.h).
struct DemoEpisode {
  std::string file;  // bag file name, relative to the dataset directory
  std::uint32_t seed = 0;
  int num_frames = 0;            // steps + 1 observations
  std::size_t first_frame = 0;   // index of frame 0 in the dataset's frame buffer
  std::size_t first_action = 0;  // index of action 0 in the action buffer
  std::uint64_t file_bytes = 0;  // size of the bag on disk (0 for in-memory episodes)
  // The success rule it was recorded under (pointmass: consecutive steps on the target that
  // ended it; -1 for a bag recorded before the rule was recorded, which ended on the target
  // at the step limit; 0 for pinpad and in-memory episodes).
  int success_hold_steps = 0;
  // Its bag's content digest matched the frames and actions read (false: the bag carries
  // none, e.g. recorded by stock `rosbag record` or before digests were recorded).
  bool verified = false;
  int numSteps() const { return num_frames - 1; }
};

// Topics to read from bags our recorder did not write (stock `rosbag record`, a camera bag);
// empty: found by type (the bag's only image topic, its only or .../action_applied action
// topic). Bags of our recorder always use their fixed topics.
struct BagTopicNames {
  std::string image;
  std::string action;
  // A robot's commands (geometry_msgs/Twist, std_msgs/Float64MultiArray) as actions, by the
  // robot file's mapping; each command pairs with the latest frame before it (bag time).
  std::optional<CommandMapping> command;
};

struct DatasetLoadOptions {
  // Broken bags are an error unless this is set; skipped files are then listed in
  // DemoDataset::skipped().
  bool skip_invalid = false;
  // Only these bag files (relative names) are loaded when non-empty.
  std::vector<std::string> only_files;
  // When false, frames are validated but not kept (summaries of large datasets): frame()
  // then throws and pixelBytes() is 0, while totalFrames() still counts them.
  bool keep_frames = true;
  // Bags read in parallel (each thread its own rosbag::Bag); 0: the hardware's cores, at
  // most 4. The result does not depend on it.
  int num_threads = 0;
  BagTopicNames topics;
  // A bag without actions (images only) is a broken training demo; false accepts it (a demo
  // to condition a policy on; its episode then has no actions: actionDim() may be 0).
  bool require_actions = true;
};

// All demos of one dataset directory in memory: frames as uint8 HWC rgb in one contiguous
// buffer, actions as float (continuous: action_dim values; discrete: the index as a float).
// Options reading a dataset recorded from the topics of a robot file (loadRobotConfig;
// throws ConfigError); "": the defaults (ssosil_msgs/Action topics).
DatasetLoadOptions robotLoadOptions(const std::string& robot_file);

class DemoDataset {
 public:
  DemoDataset();  // empty
  ~DemoDataset();
  DemoDataset(const DemoDataset& other);  // deep copy, frames included
  DemoDataset& operator=(const DemoDataset& other);
  DemoDataset(DemoDataset&& other) noexcept;
  DemoDataset& operator=(DemoDataset&& other) noexcept;

  // Reads every *.bag in `dir` (sorted by name; `.bag.active` files, still being
  // recorded, and other files are ignored) with rosbag's storage API, validating each bag:
  // readable, the image, action and episode_info topics present, images == actions + 1,
  // episode_info steps == actions, colour frames (stored as rgb8), one image size, env and
  // action type per dataset (the first valid bag's), no empty episode, no NaN/inf or
  // out-of-range action. A bag without episode info (stock `rosbag record` of the sim's
  // image and action topics, optionally its status) is an unverified episode whose actions
  // are matched to frames by stamp; its task is its status' or unknown. Throws
  // DataError "<dir>/<file>: <problem>" for the first broken bag in name order, unless
  // skip_invalid. A valid bag of another env, image size or action type is not skipped:
  // the directory then holds two datasets and the load fails, listing those bags. Memory: the
  // pixels plus a few MB; the buffer is sized from the bag indexes up front.
  static DemoDataset load(const std::string& dir, const DatasetLoadOptions& options = {});

  // Builds a dataset from memory (tests, synthetic data). `frames` holds all frames of all
  // episodes back to back, in `episodes` order; `actions` likewise. Each episode's
  // first_frame / first_action are recomputed from that order. Throws DataError when the
  // buffer sizes do not match the episodes or a file name repeats.
  static DemoDataset fromMemory(std::string env, int width, int height, int action_dim,
                                bool discrete_actions, std::vector<DemoEpisode> episodes,
                                std::vector<std::uint8_t> frames, std::vector<float> actions);

  const std::string& dir() const { return dir_; }
  const std::string& env() const { return env_; }
  int imageWidth() const { return width_; }
  int imageHeight() const { return height_; }
  std::size_t frameBytes() const { return static_cast<std::size_t>(width_) * height_ * 3; }
  int actionDim() const { return action_dim_; }  // 2 (pointmass) or 1 (pinpad index)
  int numActionClasses() const { return discrete_ ? 5 : 0; }
  bool discreteActions() const { return discrete_; }

  std::size_t numEpisodes() const { return episodes_.size(); }
  const DemoEpisode& episode(std::size_t i) const { return episodes_[i]; }
  const std::vector<DemoEpisode>& episodes() const { return episodes_; }
  // Index of the episode with this file name, or -1.
  long findEpisode(const std::string& file) const;

  const std::uint8_t* frame(std::size_t episode, int t) const;
  const float* action(std::size_t episode, int t) const;
  std::size_t totalFrames() const { return total_frames_; }
  std::size_t totalActions() const { return actions_.size() / (action_dim_ > 0 ? action_dim_ : 1); }
  std::size_t pixelBytes() const { return frames_size_; }
  // Bytes allocated for pixels (>= pixelBytes(); the loader allocates once, up front, from
  // the bag indexes: more only when bags it counted turned out broken).
  std::size_t pixelCapacityBytes() const { return frames_capacity_; }
  // Sum of the loaded bags' sizes on disk.
  std::uint64_t bytesOnDisk() const;

  // Stable hash of the dataset's files and contents summary (names, sizes, frame counts);
  // checkpoints record it so a changed dataset is detected.
  const std::string& fingerprint() const { return fingerprint_; }
  const std::vector<std::string>& skipped() const { return skipped_; }
  // The topic options it was loaded with (to read the same bags' episode info again).
  const BagTopicNames& topics() const { return topics_; }

 private:
  class Loader;  // load()'s passes

  void computeFingerprint();
  void buildIndex();  // index_by_file_; throws DataError on a repeated file name

  std::string dir_;
  std::string env_;
  int width_ = 0;
  int height_ = 0;
  int action_dim_ = 0;
  bool discrete_ = false;
  std::vector<DemoEpisode> episodes_;
  // Not a std::vector: the loader fills the buffer in place from several threads and must
  // not pay for zero-filling gigabytes first.
  std::unique_ptr<std::uint8_t[]> frames_;
  std::size_t frames_size_ = 0;
  std::size_t frames_capacity_ = 0;
  std::vector<float> actions_;
  std::size_t total_frames_ = 0;
  std::unordered_map<std::string, std::size_t> index_by_file_;  // findEpisode
  std::string fingerprint_;
  std::vector<std::string> skipped_;
  BagTopicNames topics_;
};

}  // namespace ssosil_learning
