#include "ssosil_learning/relabel/encoder_view.h"

#include <algorithm>
#include <numeric>
#include <set>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace detail {

std::vector<float> embedEpisodesOf(const Embedder& embedder, const DemoDataset& dataset,
                                   const std::vector<std::size_t>& episodes) {
  std::vector<std::size_t> which = episodes;
  if (which.empty()) {
    which.resize(dataset.numEpisodes());
    std::iota(which.begin(), which.end(), 0);
  }
  const ModelConfig& model = embedder.config().model;
  const int keep_max = std::max(2, model.frame_stack);  // a demo needs 2 frames
  const bool unique = std::set<std::size_t>(which.begin(), which.end()).size() == which.size();
  std::size_t kept_frames = 0;
  for (std::size_t e : which) {
    if (e >= dataset.numEpisodes()) throw DataError("embed: episode index out of range");
    kept_frames += std::min(dataset.episode(e).num_frames, keep_max);
  }
  // Worth it only when most frames would go unread.
  if (model.demo_encoder != "final_frame" || !unique || 2 * kept_frames > dataset.totalFrames())
    return embedder.embed(dataset, which);

  const std::size_t fb = dataset.frameBytes();
  const int ad = dataset.actionDim();
  std::vector<DemoEpisode> eps;
  std::vector<std::uint8_t> frames;
  std::vector<float> actions;
  eps.reserve(which.size());
  frames.reserve(kept_frames * fb);
  actions.reserve((kept_frames - which.size()) * ad);
  for (std::size_t e : which) {
    const DemoEpisode& src = dataset.episode(e);
    const int keep = std::min(src.num_frames, keep_max);
    const int first = src.num_frames - keep;
    DemoEpisode ep = src;
    ep.num_frames = keep;
    eps.push_back(ep);
    for (int t = first; t < src.num_frames; ++t) {
      const std::uint8_t* f = dataset.frame(e, t);
      frames.insert(frames.end(), f, f + fb);
    }
    for (int t = first; t + 1 < src.num_frames; ++t) {
      const float* a = dataset.action(e, t);
      actions.insert(actions.end(), a, a + ad);
    }
  }
  const DemoDataset view = DemoDataset::fromMemory(
      dataset.env(), dataset.imageWidth(), dataset.imageHeight(), ad, dataset.discreteActions(),
      std::move(eps), std::move(frames), std::move(actions));
  return embedder.embed(view);
}

}  // namespace detail
}  // namespace ssosil_learning
