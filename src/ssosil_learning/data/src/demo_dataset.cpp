#include "ssosil_learning/data/demo_dataset.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/fnv_hash.h"

namespace ssosil_learning {

DemoDataset::DemoDataset() = default;
DemoDataset::~DemoDataset() = default;
DemoDataset::DemoDataset(DemoDataset&& other) noexcept = default;
DemoDataset& DemoDataset::operator=(DemoDataset&& other) noexcept = default;

DemoDataset::DemoDataset(const DemoDataset& other)
    : dir_(other.dir_),
      env_(other.env_),
      width_(other.width_),
      height_(other.height_),
      action_dim_(other.action_dim_),
      discrete_(other.discrete_),
      episodes_(other.episodes_),
      frames_size_(other.frames_size_),
      frames_capacity_(other.frames_size_),
      actions_(other.actions_),
      total_frames_(other.total_frames_),
      index_by_file_(other.index_by_file_),
      fingerprint_(other.fingerprint_),
      skipped_(other.skipped_) {
  if (frames_size_ > 0) {
    frames_.reset(new std::uint8_t[frames_size_]);
    std::memcpy(frames_.get(), other.frames_.get(), frames_size_);
  }
}

DemoDataset& DemoDataset::operator=(const DemoDataset& other) {
  if (this != &other) *this = DemoDataset(other);
  return *this;
}

DemoDataset DemoDataset::fromMemory(std::string env, int width, int height, int action_dim,
                                    bool discrete_actions, std::vector<DemoEpisode> episodes,
                                    std::vector<std::uint8_t> frames, std::vector<float> actions) {
  if (width <= 0 || height <= 0) throw DataError("fromMemory: image size must be positive");
  if (action_dim <= 0 || (discrete_actions && action_dim != 1))
    throw DataError("fromMemory: action_dim must be positive (1 for discrete actions)");
  DemoDataset ds;
  ds.env_ = std::move(env);
  ds.width_ = width;
  ds.height_ = height;
  ds.action_dim_ = action_dim;
  ds.discrete_ = discrete_actions;
  std::size_t num_actions = 0;
  for (DemoEpisode& ep : episodes) {
    if (ep.num_frames < 2)
      throw DataError("fromMemory: " + ep.file + ": an episode needs at least 2 frames");
    ep.first_frame = ds.total_frames_;
    ep.first_action = num_actions;
    ds.total_frames_ += ep.num_frames;
    num_actions += ep.numSteps();
  }
  if (frames.size() != ds.total_frames_ * ds.frameBytes())
    throw DataError("fromMemory: " + std::to_string(frames.size()) +
                    " frame bytes, episodes need " +
                    std::to_string(ds.total_frames_ * ds.frameBytes()));
  if (actions.size() != num_actions * action_dim)
    throw DataError("fromMemory: " + std::to_string(actions.size()) +
                    " action values, episodes need " + std::to_string(num_actions * action_dim));
  ds.episodes_ = std::move(episodes);
  ds.frames_size_ = ds.frames_capacity_ = frames.size();
  ds.frames_.reset(new std::uint8_t[frames.size()]);
  std::memcpy(ds.frames_.get(), frames.data(), frames.size());
  ds.actions_ = std::move(actions);
  ds.buildIndex();
  ds.computeFingerprint();
  return ds;
}

long DemoDataset::findEpisode(const std::string& file) const {
  const auto it = index_by_file_.find(file);
  return it == index_by_file_.end() ? -1 : static_cast<long>(it->second);
}

const std::uint8_t* DemoDataset::frame(std::size_t episode, int t) const {
  if (episode >= episodes_.size() || t < 0 || t >= episodes_[episode].num_frames)
    throw std::out_of_range("DemoDataset::frame(" + std::to_string(episode) + ", " +
                            std::to_string(t) + ") out of range");
  if (!frames_) throw DataError(dir_ + ": frames were not kept (keep_frames = false)");
  return frames_.get() + (episodes_[episode].first_frame + t) * frameBytes();
}

const float* DemoDataset::action(std::size_t episode, int t) const {
  if (episode >= episodes_.size() || t < 0 || t >= episodes_[episode].numSteps())
    throw std::out_of_range("DemoDataset::action(" + std::to_string(episode) + ", " +
                            std::to_string(t) + ") out of range");
  return actions_.data() + (episodes_[episode].first_action + t) * action_dim_;
}

std::uint64_t DemoDataset::bytesOnDisk() const {
  std::uint64_t total = 0;
  for (const DemoEpisode& ep : episodes_) total += ep.file_bytes;
  return total;
}

void DemoDataset::buildIndex() {
  index_by_file_.clear();
  index_by_file_.reserve(episodes_.size());
  for (std::size_t i = 0; i < episodes_.size(); ++i)
    if (!index_by_file_.emplace(episodes_[i].file, i).second)
      throw DataError(episodes_[i].file + ": appears twice in the dataset");
}

void DemoDataset::computeFingerprint() {
  // Names, sizes and frame counts catch added, removed and re-recorded bags; the actions
  // (a few MB at most) catch a bag rewritten with the same length. Pixels are left out to
  // keep this cheap.
  detail::Fnv1a64 h;
  h.addString("ssosil_dataset_v1");
  h.addString(env_);
  h.addValue(static_cast<std::int32_t>(width_));
  h.addValue(static_cast<std::int32_t>(height_));
  h.addValue(static_cast<std::int32_t>(action_dim_));
  for (const DemoEpisode& ep : episodes_) {
    h.addString(ep.file);
    h.addValue(static_cast<std::uint64_t>(ep.file_bytes));
    h.addValue(static_cast<std::int32_t>(ep.num_frames));
  }
  h.addBytes(actions_.data(), actions_.size() * sizeof(float));
  fingerprint_ = h.hex();
}

}  // namespace ssosil_learning
