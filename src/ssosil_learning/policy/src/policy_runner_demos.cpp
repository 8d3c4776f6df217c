// PolicyRunner's conditioning: demos from bags, a dataset or memory, checked and embedded into z.
#include "policy_runner_impl.h"

#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <mutex>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/model/batch_tensors.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

using runner_detail::initTorchThreadsOnce;
using runner_detail::sizeText;

// z of one demo (source set), checked as PolicyRunner::setDemo documents.
std::vector<float> PolicyRunner::Impl::embedOne(const RecordedDemo& demo) {
  const std::string& src = demo.source;
  // A demo without episode info (a camera bag, frames played without it) names no env:
  // its frames are taken as this checkpoint's.
  if (!demo.env.empty() && demo.env != meta.config.env)
    throw DemoError("demo " + src + " is a '" + demo.env + "' demo, the checkpoint is for '" +
                    meta.config.env + "'");
  if (demo.num_frames <= 0) throw DemoError("demo " + src + " is empty (no frames)");
  if (demo.width <= 0 || demo.height <= 0)
    throw DemoError("demo " + src + ": image size " + sizeText(demo.width, demo.height));
  const std::size_t fb = static_cast<std::size_t>(demo.width) * demo.height * 3;
  if (demo.frames.size() != fb * static_cast<std::size_t>(demo.num_frames))
    throw DemoError("demo " + src + ": " + std::to_string(demo.frames.size()) +
                    " frame bytes for " + std::to_string(demo.num_frames) + " frames of " +
                    sizeText(demo.width, demo.height));
  if (demo.expected_frames >= 0 && demo.num_frames < demo.expected_frames)
    throw DemoError("demo " + src + " is truncated: " + std::to_string(demo.num_frames) + " of " +
                    std::to_string(demo.expected_frames) + " frames (its episode info says " +
                    std::to_string(demo.expected_frames - 1) + " steps)");
  if (demo.expected_frames >= 0 && demo.num_frames > demo.expected_frames)
    throw DemoError("demo " + src + ": " + std::to_string(demo.num_frames) +
                    " frames, its episode info says " + std::to_string(demo.expected_frames) +
                    " (frames of more than one episode?)");
  if (demo.num_frames < 2)
    throw DemoError("demo " + src + " has a single frame: an episode needs at least one step");
  // Frames are resized to the model's (square) size like observations, so only the shape
  // must agree: a frame of another aspect ratio would be distorted.
  if (demo.width != demo.height)
    throw DemoError("demo " + src + " has " + sizeText(demo.width, demo.height) +
                    " images, the model takes square frames (" + sizeText(image_size, image_size) +
                    "): another aspect ratio");

  // One-episode dataset through the trainer's own path: FrameStore (INTER_AREA resize to
  // the model's size) and TensorBuilder (tokens per the demo encoder).
  initTorchThreadsOnce();
  std::vector<float> z_new;
  try {
    DemoEpisode ep;
    ep.file = "demo.bag";
    ep.seed = demo.seed;
    ep.num_frames = demo.num_frames;
    const int a_dim = meta.io.discrete ? 1 : meta.io.action_dim;
    const std::size_t n_actions = static_cast<std::size_t>(demo.num_frames - 1) * a_dim;
    const DemoDataset ds =
        DemoDataset::fromMemory(meta.config.env, demo.width, demo.height, a_dim, meta.io.discrete,
                                {ep}, demo.frames, std::vector<float>(n_actions, 0.0f));
    if (model_config.conditioning == "task") {
      if (demo.task_id < 0 || demo.task_id >= meta.io.num_tasks)
        throw DataError("the oracle checkpoint needs the demo's true task (0.." +
                        std::to_string(meta.io.num_tasks - 1) + "), it has " +
                        std::to_string(demo.task_id));
      torch::NoGradGuard no_grad;
      model->eval();
      const auto zt =
          model->embedTasks(torch::tensor({static_cast<int64_t>(demo.task_id)}, torch::kLong))
              .contiguous();
      z_new.assign(zt.data_ptr<float>(), zt.data_ptr<float>() + zt.numel());
    } else {
      const FrameStore store(ds, image_size);
      const TensorBuilder builder(store, model_config);
      z_new = embedEpisodes(model, builder, {0}, torch::Device(torch::kCPU));
    }
  } catch (const LearningError& e) {
    throw DemoError("demo " + src + ": " + e.what());
  } catch (const c10::Error& e) {
    throw DemoError("demo " + src + ": cannot embed: " + e.what_without_backtrace());
  }
  for (float v : z_new)
    if (!std::isfinite(v)) throw DemoError("demo " + src + ": its embedding is not finite");

  return z_new;
}

// The demos of one conditioning, duplicates dropped; throws DemoError for an empty list
// or demos recorded for different tasks.
std::vector<RecordedDemo> PolicyRunner::Impl::oneTaskDemos(std::vector<RecordedDemo> demos) {
  if (demos.empty()) throw DemoError("no demo to condition on (an empty list)");
  std::vector<RecordedDemo> unique;
  for (auto& d : demos) {
    if (d.source.empty()) d.source = "in-memory demo";
    bool seen_before = false;
    for (const auto& u : unique)
      seen_before =
          seen_before || (u.width == d.width && u.height == d.height && u.frames == d.frames);
    if (!seen_before) unique.push_back(std::move(d));
  }
  const auto taskText = [](const RecordedDemo& d) {
    return d.task_name.empty() ? "task " + std::to_string(d.task_id) : "task " + d.task_name;
  };
  for (std::size_t i = 0; i < unique.size(); ++i)
    for (std::size_t j = i + 1; j < unique.size(); ++j) {
      const auto& a = unique[i];
      const auto& b = unique[j];
      const bool differ = !a.task_name.empty() && !b.task_name.empty()
                              ? a.task_name != b.task_name
                              : a.task_id >= 0 && b.task_id >= 0 && a.task_id != b.task_id;
      if (differ)
        throw DemoError("demos " + a.source + " (" + taskText(a) + ") and " + b.source + " (" +
                        taskText(b) +
                        ") show different tasks: one conditioning takes demos "
                        "of one task");
    }
  return unique;
}

DemoSummary PolicyRunner::Impl::summaryOf(const RecordedDemo& demo) const {
  DemoSummary s;
  s.source = demo.source;
  s.env = meta.config.env;
  s.task_id = demo.task_id;
  s.task_name = demo.task_name;
  s.seed = demo.seed;
  s.num_frames = demo.num_frames;
  s.width = demo.width;
  s.height = demo.height;
  s.verified = demo.verified;
  return s;
}

DemoSummary PolicyRunner::Impl::condition(std::vector<RecordedDemo> demos) {
  demos = oneTaskDemos(std::move(demos));
  std::vector<float> z_new;
  for (const auto& d : demos) {
    const auto zi = embedOne(d);
    if (z_new.empty()) {
      z_new = zi;
    } else {
      for (std::size_t k = 0; k < z_new.size(); ++k) z_new[k] += zi[k];
    }
  }
  DemoSummary s = summaryOf(demos[0]);
  if (demos.size() > 1) {
    // Back to unit length, as every z in training was.
    double norm = 0;
    for (float v : z_new) norm += static_cast<double>(v) * v;
    norm = std::sqrt(norm);
    if (!(norm > 1e-6)) throw DemoError("the demos' embeddings cancel out: no direction left");
    for (float& v : z_new) v = static_cast<float>(v / norm);
    s.source = std::to_string(demos.size()) + " demos (";
    s.num_frames = 0;
    for (std::size_t i = 0; i < demos.size(); ++i) {
      s.parts.push_back(summaryOf(demos[i]));
      s.source += (i ? ", " : "") + demos[i].source;
      s.num_frames += demos[i].num_frames;
      s.verified = s.verified && demos[i].verified;
    }
    s.source += ")";
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    z = torch::from_blob(z_new.data(), {1, static_cast<int64_t>(z_new.size())}, torch::kFloat)
            .clone();
    z_values = std::move(z_new);
    summary = s;
    recordings = std::move(demos);
    conditioned = true;
    if (config.warm_up) {
      forward(torch::zeros({1, 3 * stack, image_size, image_size}));
    }
  }
  return s;
}

namespace {

// A bag read and validated by the dataset loader (PolicyRunner::setDemoFromBag).
RecordedDemo demoFromBag(const std::string& bag_path, const std::string& image_topic) {
  std::error_code ec;
  if (bag_path.empty()) throw DemoError("demo bag path is empty");
  if (!fs::is_regular_file(bag_path, ec))
    throw DemoError("demo bag " + bag_path + " does not exist");
  const fs::path path(bag_path);
  DatasetLoadOptions options;
  options.only_files = {path.filename().string()};
  options.num_threads = 1;
  options.topics.image = image_topic;
  options.require_actions = false;  // frames are all a demo needs
  DemoDataset ds;
  EpisodeTruth truth;
  try {
    ds = DemoDataset::load(path.has_parent_path() ? path.parent_path().string() : ".", options);
    const auto truths = readEpisodeTruth(ds);
    if (!truths.empty()) truth = truths[0];
  } catch (const LearningError& e) {
    throw DemoError(std::string("demo bag refused: ") + e.what());
  }
  if (ds.numEpisodes() != 1) throw DemoError("demo bag " + bag_path + ": no episode");
  RecordedDemo demo;
  const DemoEpisode& ep = ds.episode(0);
  demo.env = ds.env();
  demo.width = ds.imageWidth();
  demo.height = ds.imageHeight();
  demo.num_frames = ep.num_frames;
  demo.expected_frames = ep.num_frames;  // the loader checked images == steps + 1
  demo.frames.assign(ds.frame(0, 0), ds.frame(0, 0) + ds.frameBytes() * ep.num_frames);
  demo.task_id = truth.task_id;
  demo.task_name = truth.task_name;
  demo.seed = ep.seed;
  demo.source = bag_path;
  demo.verified = ep.verified;
  return demo;
}

// Episode `episode` of a loaded dataset; with read_task (the oracle), its true task from the
// bag's episode info.
RecordedDemo demoFromDataset(const DemoDataset& dataset, std::size_t episode, bool read_task) {
  if (episode >= dataset.numEpisodes())
    throw DemoError("demo episode " + std::to_string(episode) + " is not in the dataset (" +
                    std::to_string(dataset.numEpisodes()) + " episodes)");
  const DemoEpisode& ep = dataset.episode(episode);
  RecordedDemo demo;
  demo.env = dataset.env();
  demo.width = dataset.imageWidth();
  demo.height = dataset.imageHeight();
  demo.num_frames = ep.num_frames;
  demo.expected_frames = ep.num_frames;
  try {
    demo.frames.assign(dataset.frame(episode, 0),
                       dataset.frame(episode, 0) + dataset.frameBytes() * ep.num_frames);
  } catch (const DataError& e) {
    throw DemoError(e.what());
  }
  demo.seed = ep.seed;
  demo.source = dataset.dir().empty() ? ep.file : (fs::path(dataset.dir()) / ep.file).string();
  if (read_task && !dataset.dir().empty()) {
    // The oracle is conditioned on the demo's true task, from its bag's episode info.
    try {
      const EpisodeTruth truth = readBagTruth(demo.source);
      demo.task_id = truth.task_id;
      demo.task_name = truth.task_name;
    } catch (const std::exception& e) {
      throw DemoError(std::string("the oracle's demo: ") + e.what());  // names the bag
    }
  }
  return demo;
}

}  // namespace

DemoSummary PolicyRunner::setDemoFromBag(const std::string& bag_path,
                                         const std::string& image_topic) {
  return impl_->condition({demoFromBag(bag_path, image_topic)});
}

DemoSummary PolicyRunner::setDemosFromBags(const std::vector<std::string>& bag_paths,
                                           const std::string& image_topic) {
  std::vector<RecordedDemo> demos;
  for (const auto& p : bag_paths) demos.push_back(demoFromBag(p, image_topic));
  return impl_->condition(std::move(demos));
}

DemoSummary PolicyRunner::setDemo(const DemoDataset& dataset, std::size_t episode) {
  return impl_->condition({demoFromDataset(dataset, episode, isOracle())});
}

DemoSummary PolicyRunner::setDemos(const DemoDataset& dataset,
                                   const std::vector<std::size_t>& episodes) {
  std::vector<RecordedDemo> demos;
  for (auto e : episodes) demos.push_back(demoFromDataset(dataset, e, isOracle()));
  return impl_->condition(std::move(demos));
}

bool PolicyRunner::isOracle() const { return impl_->model_config.conditioning == "task"; }

DemoSummary PolicyRunner::setDemo(const RecordedDemo& demo) { return impl_->condition({demo}); }

DemoSummary PolicyRunner::setDemos(const std::vector<RecordedDemo>& demos) {
  return impl_->condition(demos);
}

bool PolicyRunner::conditioned() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->conditioned;
}

DemoSummary PolicyRunner::demo() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->summary;
}

std::vector<RecordedDemo> PolicyRunner::demoRecordings() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->recordings;
}

std::vector<float> PolicyRunner::embedding() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->z_values;
}

}  // namespace ssosil_learning
