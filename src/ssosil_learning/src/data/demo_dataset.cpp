#include "ssosil_learning/demo_dataset.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "data/bag_reader.h"
#include "data/fnv_hash.h"
#include "ssosil_learning/errors.h"

namespace ssosil_learning {
namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Bag files of `dir` (relative names, sorted). `.bag.active` files are still being written
// by the recorder and do not end in `.bag`, so they are left out here.
std::vector<std::string> listBags(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw DataError(dir + ": not a directory");
  std::vector<std::string> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (endsWith(name, ".bag") && it->is_regular_file(ec)) files.push_back(name);
  }
  if (ec) throw DataError(dir + ": cannot list: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

// The count checks that need only the bag index; readEpisodeBag repeats them on the data.
std::string countProblem(const detail::BagCounts& c) {
  using namespace detail;
  if (c.images == 0) return std::string("missing topic ") + IMAGE_TOPIC;
  if (c.infos == 0) return std::string("missing topic ") + EPISODE_INFO_TOPIC;
  if (c.actions == 0)
    return c.images > 1 ? std::string("missing topic ") + ACTION_TOPIC
                        : std::string("empty episode (0 actions)");
  if (c.images != c.actions + 1)
    return std::to_string(c.images) + " images for " + std::to_string(c.actions) +
           " actions (expected actions + 1)";
  return "";
}

struct Candidate {
  std::string file;
  std::string path;
  std::uint64_t bytes = 0;
  detail::BagCounts counts;
};

}  // namespace

DemoDataset DemoDataset::load(const std::string& dir, const DatasetLoadOptions& options) {
  DemoDataset ds;
  ds.dir_ = dir;

  std::vector<std::string> files;
  if (options.only_files.empty()) {
    files = listBags(dir);
    if (files.empty()) throw DataError(dir + ": no .bag files");
  } else {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw DataError(dir + ": not a directory");
    files = options.only_files;
    std::sort(files.begin(), files.end());
    files.erase(std::unique(files.begin(), files.end()), files.end());
  }

  auto fail = [&](const std::string& file, const std::string& problem) {
    if (!options.skip_invalid) throw DataError((fs::path(dir) / file).string() + ": " + problem);
    ds.skipped_.push_back(file + ": " + problem);
  };

  // Pass 1, index only: drop what the counts already show is broken and learn how many
  // frames and actions to reserve, so the pixel buffer is allocated once.
  detail::BagReader reader;
  std::vector<Candidate> candidates;
  candidates.reserve(files.size());
  for (const std::string& file : files) {
    Candidate c;
    c.file = file;
    c.path = (fs::path(dir) / file).string();
    if (!endsWith(file, ".bag")) {
      fail(file, "not a .bag file");
      continue;
    }
    std::error_code ec;
    c.bytes = fs::file_size(c.path, ec);
    if (ec) {
      fail(file, "cannot stat: " + ec.message());
      continue;
    }
    std::string problem;
    try {
      c.counts = reader.countMessages(c.path);
      problem = countProblem(c.counts);
    } catch (const std::exception& e) {
      problem = std::string("cannot read bag: ") + e.what();
    }
    if (!problem.empty()) {
      fail(file, problem);
      continue;
    }
    candidates.push_back(std::move(c));
  }

  std::size_t frames_left = 0;
  std::size_t actions_left = 0;
  for (const Candidate& c : candidates) {
    frames_left += c.counts.images;
    actions_left += c.counts.actions;
  }

  // Pass 2: read and validate each bag; the first valid one fixes env, image size and
  // action type for the rest.
  detail::EpisodeExpectation expect;
  for (const Candidate& c : candidates) {
    const std::size_t frames_before = ds.frames_.size();
    const std::size_t actions_before = ds.actions_.size();
    std::string problem;
    detail::EpisodeContents got;
    try {
      got = reader.readEpisode(c.path, expect, options.keep_frames, frames_left, actions_left,
                               ds.frames_, ds.actions_);
    } catch (const DataError& e) {
      problem = e.what();
    } catch (const std::exception& e) {
      problem = std::string("cannot read bag: ") + e.what();
    }
    frames_left -= c.counts.images;
    actions_left -= c.counts.actions;
    if (!problem.empty()) {
      ds.frames_.resize(frames_before);  // roll back the partial episode
      ds.actions_.resize(actions_before);
      fail(c.file, problem);
      continue;
    }
    if (!expect.known) {
      expect.known = true;
      expect.env = got.info.env;
      expect.first_file = c.file;
      expect.width = got.width;
      expect.height = got.height;
      expect.action_dim = got.action_dim;
      expect.discrete = got.discrete;
    }
    DemoEpisode ep;
    ep.file = c.file;
    ep.seed = got.info.seed;
    ep.num_frames = got.num_images;
    ep.first_frame = ds.total_frames_;
    ep.first_action = actions_before / got.action_dim;
    ep.file_bytes = c.bytes;
    ds.total_frames_ += got.num_images;
    ds.episodes_.push_back(std::move(ep));
  }

  if (ds.episodes_.empty())
    throw DataError(dir + ": no valid demo bags (" + std::to_string(ds.skipped_.size()) +
                    " skipped)");
  ds.env_ = expect.env;
  ds.width_ = expect.width;
  ds.height_ = expect.height;
  ds.action_dim_ = expect.action_dim;
  ds.discrete_ = expect.discrete;

  // Only skipped bags leave reserved room unused; give it back when it is a lot (the copy
  // is rare and bounded by what is kept).
  if (ds.frames_.capacity() > ds.frames_.size() + ds.frames_.size() / 4) ds.frames_.shrink_to_fit();
  if (ds.actions_.capacity() > ds.actions_.size() + ds.actions_.size() / 4)
    ds.actions_.shrink_to_fit();

  ds.buildIndex();
  ds.computeFingerprint();
  return ds;
}

DemoDataset DemoDataset::fromMemory(std::string env, int width, int height, int action_dim,
                                    bool discrete_actions, std::vector<DemoEpisode> episodes,
                                    std::vector<std::uint8_t> frames,
                                    std::vector<float> actions) {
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
    throw DataError("fromMemory: " + std::to_string(frames.size()) + " frame bytes, episodes need " +
                    std::to_string(ds.total_frames_ * ds.frameBytes()));
  if (actions.size() != num_actions * action_dim)
    throw DataError("fromMemory: " + std::to_string(actions.size()) + " action values, episodes need " +
                    std::to_string(num_actions * action_dim));
  ds.episodes_ = std::move(episodes);
  ds.frames_ = std::move(frames);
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
  if (frames_.empty()) throw DataError(dir_ + ": frames were not kept (keep_frames = false)");
  return frames_.data() + (episodes_[episode].first_frame + t) * frameBytes();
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
