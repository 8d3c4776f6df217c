// bench_relabel: one whole relabel of a pointmass-sized dataset beside FAISS's exact search
// and a brute-force torch matmul on the same embeddings (bench_relabel --help).
#include <omp.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <unordered_set>
#include <vector>

#include <faiss/IndexFlat.h>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/eval/ground_truth.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/relabel/encoder_view.h"
#include "ssosil_learning/relabel/knn.h"
#include "ssosil_learning/relabel/relabeler.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/run_files.h"
#include "tool_cli.h"

namespace fs = std::filesystem;
using namespace ssosil_learning;

namespace {

using Clock = std::chrono::steady_clock;

const char* DESCRIPTION =
    "One whole relabel (embed + kNN + files) of a pointmass-sized dataset, beside FAISS's own\n"
    "exact search and a brute-force torch matmul (addmm + topk) on the same embeddings, in one\n"
    "process. Without --dataset it synthesises a DemoDataset::fromMemory of pointmass-like\n"
    "episodes (64x64 frames, 10 tasks, 2 labelled demos per task, the rest unlabelled).\n"
    "Without --checkpoint the teacher is the config's model at its seeded initialisation\n"
    "(saved by a Trainer): the weights do not change the cost. Goal: the whole relabel of 8000\n"
    "demos in < 10 s on 2 cores.\n";

// Pointmass-like demos: a grey floor, a target and a distractor square (colours by task) and
// a white agent walking from a random start to the target.
DemoDataset synthesise(int episodes, int frames, int size, std::vector<int>& tasks) {
  static const std::uint8_t COLOURS[10][3] = {
      {230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},  {245, 130, 48},
      {145, 30, 180}, {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {128, 128, 0}};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pos(4, size - 8);
  const std::size_t fb = static_cast<std::size_t>(size) * size * 3;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(episodes) * frames * fb);
  std::vector<float> actions(static_cast<std::size_t>(episodes) * (frames - 1) * 2);
  std::vector<DemoEpisode> eps(episodes);
  tasks.resize(episodes);
  const auto square = [&](std::uint8_t* f, int r0, int c0, int side, const std::uint8_t* c) {
    for (int r = r0; r < std::min(size, r0 + side); ++r)
      for (int cc = c0; cc < std::min(size, c0 + side); ++cc)
        std::copy_n(c, 3, f + (static_cast<std::size_t>(r) * size + cc) * 3);
  };
  const std::uint8_t white[3] = {255, 255, 255};
  for (int e = 0; e < episodes; ++e) {
    const int task = e % 10;
    tasks[e] = task;
    eps[e].file = "synthetic_" + std::to_string(e) + ".bag";
    eps[e].seed = static_cast<std::uint32_t>(e);
    eps[e].num_frames = frames;
    const int tr = pos(rng), tc = pos(rng), dr = pos(rng), dc = pos(rng);
    const int sr = pos(rng), sc = pos(rng);
    for (int t = 0; t < frames; ++t) {
      std::uint8_t* f = pixels.data() + (static_cast<std::size_t>(e) * frames + t) * fb;
      std::fill(f, f + fb, 90);
      square(f, tr, tc, 5, COLOURS[task]);
      square(f, dr, dc, 5, COLOURS[(task + 3) % 10]);
      const double a = static_cast<double>(t) / (frames - 1);
      square(f, static_cast<int>(sr + a * (tr - sr)), static_cast<int>(sc + a * (tc - sc)), 3,
             white);
      if (t + 1 < frames) {
        float* act = actions.data() + (static_cast<std::size_t>(e) * (frames - 1) + t) * 2;
        act[0] = static_cast<float>(std::tanh((tr - sr) / 10.0));
        act[1] = static_cast<float>(std::tanh((tc - sc) / 10.0));
      }
    }
  }
  return DemoDataset::fromMemory("pointmass", size, size, 2, false, std::move(eps),
                                 std::move(pixels), std::move(actions));
}

// Mean share of b's neighbour sets found in a's ([n x k] each).
double agreement(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b,
                 std::size_t n, int k) {
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::unordered_set<std::int64_t> s(a.begin() + i * k, a.begin() + (i + 1) * k);
    int hits = 0;
    for (int j = 0; j < k; ++j) hits += s.count(b[i * k + j]) ? 1 : 0;
    total += static_cast<double>(hits) / k;
  }
  return total / n;
}

// The demos: a dataset's bags (15 % labelled, no validation: every demo is a training demo) or
// synthetic ones (2 labelled per task).
struct Demos {
  std::shared_ptr<DemoDataset> dataset;
  std::vector<int> tasks;
  LabelSet labels;
  std::string source;
};

Demos loadDemos(const std::string& dataset_dir, int episodes, int frames, int size) {
  const auto t = Clock::now();
  Demos d;
  if (!dataset_dir.empty()) {
    d.dataset = std::make_shared<DemoDataset>(DemoDataset::load(dataset_dir));
    d.tasks = readTrueTasks(*d.dataset);
    SplitOptions split;
    split.labelled_fraction = 0.15;
    split.validation_fraction = 0.0;
    d.labels = makeSplit(*d.dataset, d.tasks, numTasksForEnv(d.dataset->env()), split);
    d.source = "dataset " + dataset_dir + " (loaded in " + std::to_string(secondsSince(t)) + " s)";
    return d;
  }
  d.dataset = std::make_shared<DemoDataset>(synthesise(episodes, frames, size, d.tasks));
  d.labels.env = "pointmass";
  d.labels.labelled_fraction = 20.0 / episodes;
  for (int e = 0; e < episodes; ++e)
    if (e < 20)
      d.labels.labelled.push_back({d.dataset->episode(e).file, d.tasks[e]});
    else
      d.labels.unlabelled.push_back(d.dataset->episode(e).file);
  d.source = "synthetic fromMemory " + std::to_string(episodes) + " x " + std::to_string(frames) +
             " frames " + std::to_string(size) + "x" + std::to_string(size) + " (made in " +
             std::to_string(secondsSince(t)) + " s)";
  return d;
}

// The teacher's checkpoint in <work>/teacher: the given one (linked) or, without one, the
// config's model at its seeded initialisation.
std::string prepareTeacher(const std::string& checkpoint, const std::string& config_path,
                           const Demos& demos, int threads, const std::string& work) {
  fs::remove_all(work);
  fs::create_directories(work);
  if (!checkpoint.empty()) {
    fs::create_directory_symlink(fs::absolute(checkpoint), work + "/teacher");
    return checkpoint;
  }
  ExperimentConfig cfg = loadExperimentConfig(config_path);
  cfg.env = demos.dataset->env();
  cfg.threads = threads;
  cfg.run_dir = "";
  cfg.plot_script = "none";
  Trainer trainer(cfg, demos.dataset, demos.labels);
  return trainer.saveCheckpoint(work + "/teacher");
}

// FAISS's exact all-vs-all search: each row's k nearest other rows ([n x k]).
std::vector<std::int64_t> faissNeighbours(const std::vector<float>& z, std::size_t n, int dim,
                                          int k) {
  const int kk = k + 1;  // the row itself comes back too
  faiss::IndexFlatL2 flat(dim);
  flat.add(static_cast<faiss::Index::idx_t>(n), z.data());
  std::vector<faiss::Index::idx_t> ids(n * kk);
  std::vector<float> dist(n * kk);
  flat.search(static_cast<faiss::Index::idx_t>(n), z.data(), kk, dist.data(), ids.data());
  std::vector<std::int64_t> out(n * k);
  for (std::size_t i = 0; i < n; ++i) {
    int found = 0;
    for (int j = 0; j < kk && found < k; ++j)
      if (ids[i * kk + j] >= 0 && static_cast<std::size_t>(ids[i * kk + j]) != i)
        out[i * k + found++] = ids[i * kk + j];
  }
  return out;
}

constexpr long TORCH_CHUNK = 1024;

// The same by brute force in torch: distances by addmm, chunks of rows, topk.
std::vector<std::int64_t> torchNeighbours(const std::vector<float>& z, std::size_t n, int dim,
                                          int k) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x =
      torch::from_blob(const_cast<float*>(z.data()), {static_cast<long>(n), dim}).clone();
  const torch::Tensor norms = (x * x).sum(1);
  const torch::Tensor xt = x.t().contiguous();
  std::vector<std::int64_t> out(n * k);
  for (long s = 0; s < static_cast<long>(n); s += TORCH_CHUNK) {
    const long e = std::min<long>(n, s + TORCH_CHUNK);
    const torch::Tensor q = x.slice(0, s, e);
    // |q - x|^2 = |q|^2 + |x|^2 - 2 q.x, the last two in one addmm.
    torch::Tensor d = torch::addmm(norms.unsqueeze(0), q, xt, 1.0, -2.0);
    d.add_(norms.slice(0, s, e).unsqueeze(1));
    // Self: +inf on the diagonal, so k (not k+1) suffices.
    d.diagonal(s, 0, 1).fill_(INFINITY);
    const auto top = std::get<1>(d.topk(k, 1, /*largest=*/false, /*sorted=*/true));
    const auto acc = top.accessor<std::int64_t, 2>();
    for (long i = 0; i < e - s; ++i)
      for (int j = 0; j < k; ++j) out[(s + i) * k + j] = acc[i][j];
  }
  return out;
}

// The training demos' embeddings searched three ways, all-vs-all: the core's kNN, FAISS's
// exact search and brute-force torch; their times and agreement.
void compareSearches(const Embedder& probe, const Demos& demos, int k, int threads) {
  const DemoDataset& dataset = *demos.dataset;
  const LabelSet& labels = demos.labels;
  const std::size_t n = labels.labelled.size() + labels.unlabelled.size();
  std::vector<std::size_t> rows;
  for (const auto& l : labels.labelled) rows.push_back(dataset.findEpisode(l.file));
  for (const auto& f : labels.unlabelled) rows.push_back(dataset.findEpisode(f));
  std::sort(rows.begin(), rows.end());
  auto t = Clock::now();
  const std::vector<float> z = ssosil_learning::detail::embedEpisodesOf(probe, dataset, rows);
  const double embed2_s = secondsSince(t);
  t = Clock::now();
  const std::vector<float> z_full = probe.embed(dataset, rows);
  const double embed_full_s = secondsSince(t);
  if (z_full != z) throw std::runtime_error("trimmed and full embeddings differ");
  const int dim = probe.dim();

  KnnOptions options;
  options.k = k;
  options.threads = threads;
  const KnnResult core = nearestNeighbours(z, dim, options);
  const double core_s = core.build_seconds + core.search_seconds;

  t = Clock::now();
  const std::vector<std::int64_t> faiss_ids = faissNeighbours(z, n, dim, k);
  const double faiss_s = secondsSince(t);

  t = Clock::now();
  const std::vector<std::int64_t> torch_ids = torchNeighbours(z, n, dim, k);
  const double torch_s = secondsSince(t);

  std::cout << std::setprecision(3) << "same embeddings (" << n << "x" << dim
            << "), all-vs-all k=" << k << ":\n"
            << "  embedding again (warm): " << embed2_s << " s (" << std::setprecision(0)
            << n / embed2_s << " demos/s); through Embedder::embed on the whole dataset "
            << std::setprecision(3) << embed_full_s << " s (" << std::setprecision(0)
            << n / embed_full_s << " demos/s, bit-identical z)\n"
            << std::setprecision(3) << "  core nearestNeighbours (flat): " << core_s << " s (build "
            << core.build_seconds << ", search " << core.search_seconds << ")\n"
            << "  FAISS IndexFlatL2 add+search: " << faiss_s << " s\n"
            << "  torch addmm+topk (chunks of " << TORCH_CHUNK << "): " << torch_s << " s\n"
            << std::setprecision(2) << "  ratios: core/FAISS " << core_s / faiss_s
            << ", torch/FAISS " << torch_s / faiss_s << "; neighbour agreement core~FAISS "
            << std::setprecision(4) << agreement(faiss_ids, core.ids, n, k) << ", torch~FAISS "
            << agreement(faiss_ids, torch_ids, n, k) << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(DESCRIPTION, "bench_relabel");
  std::string dataset_dir, checkpoint, work, neighbours = "training";
  std::string config_path = "config/pointmass.yaml";
  int episodes = 8000, frames = 51, size = 64, k = 200, threads = 2;
  CLI::Option* dataset_opt =
      app.add_option("--dataset", dataset_dir, "demo bags directory (instead of synthetic demos)");
  app.add_option("--episodes", episodes, "synthetic demos (without --dataset)")
      ->capture_default_str();
  app.add_option("--frames", frames, "frames per synthetic demo")->capture_default_str();
  app.add_option("--size", size, "side of the synthetic frames")->capture_default_str();
  app.add_option("--config", config_path, "trainer config of the untrained teacher")
      ->capture_default_str();
  app.add_option("--checkpoint", checkpoint,
                 "the teacher: a checkpoint or run directory (default: the config's model)");
  app.add_option("--k", k, "neighbours per demo")->capture_default_str();
  app.add_option("--neighbours", neighbours, "neighbour pool: training or unlabelled")
      ->capture_default_str();
  app.add_option("--threads", threads, "torch and FAISS threads")->capture_default_str();
  CLI::Option* work_opt =
      app.add_option("--work", work,
                     "scratch directory, emptied first and removed at the end (default: "
                     "ssosil_bench_relabel in the temp directory)");
  return cli::runTool(app, argc, argv, [&] {
    // In the body, so that an unusable TMPDIR is reported like any other error.
    if (!work_opt->count()) work = (fs::temp_directory_path() / "ssosil_bench_relabel").string();
    torch::set_num_threads(threads);
    omp_set_num_threads(threads);

    const Demos demos = loadDemos(dataset_opt->count() ? dataset_dir : "", episodes, frames, size);
    const std::shared_ptr<DemoDataset>& dataset = demos.dataset;
    const std::vector<int>& tasks = demos.tasks;
    const LabelSet& labels = demos.labels;
    const std::size_t n = labels.labelled.size() + labels.unlabelled.size();

    checkpoint = prepareTeacher(checkpoint, config_path, demos, threads, work);
    const Embedder probe(checkpoint, threads);
    std::cout << "bench_relabel: " << demos.source << "; " << n << " training demos ("
              << labels.unlabelled.size() << " unlabelled), k " << k << ", threads " << threads
              << ", teacher " << checkpoint << " (image " << probe.config().model.image_size
              << ", demo encoder " << probe.config().model.demo_encoder << ", z " << probe.dim()
              << "), commit " << sourceGitCommit() << std::endl;

    // 1. The whole relabel, as the pipeline and /relabel run it.
    RelabelRequest request;
    request.k = k;
    request.out_dir = work + "/relabel_round_1";
    request.teacher_checkpoint = work + "/teacher";
    request.threads = threads;
    request.neighbours = neighbours;
    RelabelHooks hooks;
    hooks.true_tasks = [&](const DemoDataset&) { return tasks; };
    const RelabelResult r = relabel(request, *dataset, labels, hooks);
    const double rate = r.num_demos / r.embed_seconds;
    std::cout << std::fixed << std::setprecision(2) << "relabel(): " << r.num_demos
              << " demos embedded in " << r.embed_seconds << " s (" << std::setprecision(0) << rate
              << " demos/s), kNN " << std::setprecision(2) << r.knn_seconds << " s, files "
              << r.seconds - r.embed_seconds - r.knn_seconds << " s, total " << r.seconds
              << " s -> " << r.num_pairs
              << " pairs (goal < 10 s: " << (r.seconds < 10 ? "met" : "NOT met") << ")"
              << std::endl;
    const auto t = Clock::now();
    const FrameStore store(*dataset, probe.config().model.image_size);
    const double resize_s = secondsSince(t);
    std::cout << "  of the embedding: frame store (resize of all " << dataset->totalFrames()
              << " frames to " << store.size() << "x" << store.size() << ") " << resize_s << " s"
              << std::endl;

    compareSearches(probe, demos, k, threads);
    std::cout << std::setprecision(2) << "summary: relabel " << r.seconds << " s = embed "
              << r.embed_seconds << " (" << std::setprecision(0) << rate << " demos/s) + kNN "
              << std::setprecision(2) << r.knn_seconds << " + files "
              << r.seconds - r.embed_seconds - r.knn_seconds << "; kNN share "
              << std::setprecision(1) << 100.0 * r.knn_seconds / r.seconds << " %" << std::endl;
    fs::remove_all(work);
    return 0;
  });
}
