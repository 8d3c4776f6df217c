#include "ssosil_learning/train/trainer.h"

#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/distributed/worker_group.h"
#include "ssosil_learning/model/augment.h"
#include "ssosil_learning/model/batch_tensors.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/hue_rotation.h"
#include "ssosil_learning/model/imitation_loss.h"
#include "ssosil_learning/model/info_nce.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/train/batch_sampler.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/process_heap.h"
#include "ssosil_learning/util/run_files.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

const std::array<const char*, 4> LOSS_NAMES = {"imitation", "contrastive", "self_supervised",
                                               "pseudo_imitation"};
constexpr int MAX_SKIPPED_IN_A_ROW = 20;

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  std::ostringstream os;
  if (s >= 3600)
    os << s / 3600 << "h" << std::setw(2) << std::setfill('0') << (s % 3600) / 60 << "m";
  else if (s >= 60)
    os << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
  else
    os << s << "s";
  return os.str();
}

// Every token row of demo i rotated by angles[i] (segment by segment).
void rotateDemoHue(DemoInput& demos, const std::vector<float>& angles) {
  for (auto& seg : demos.segments) {
    const auto per_demo = torch::tensor(angles, torch::kFloat);
    const auto rows = torch::repeat_interleave(per_demo, torch::tensor(seg.lengths, torch::kLong));
    seg.frames = rotateHue(seg.frames, rows);
  }
}

// The hue angle of each sample of `batch` [begin, end): its pair's.
void appendSampleHues(const PairBatch& batch, const std::vector<float>& pair_angles,
                      std::int64_t begin, std::int64_t end, std::vector<float>& out) {
  for (auto i = begin; i < end; ++i) out.push_back(pair_angles[batch.sample_pair[i]]);
}

}  // namespace

std::string trainingIdentity(const ExperimentConfig& config, const DemoDataset& dataset,
                             const LabelSet& labels) {
  ExperimentConfig c = config;
  const ExperimentConfig defaults;
  c.threads = defaults.threads;
  c.device = defaults.device;
  c.dataset_dir = c.labels_file = c.run_dir = c.plot_script = "";
  c.log_every_seconds = defaults.log_every_seconds;
  std::ostringstream os;
  os << experimentConfigToYaml(c) << "\ndataset_fingerprint: " << dataset.fingerprint()
     << "\nlabels: " << labels.labelled.size() << " labelled, " << labels.unlabelled.size()
     << " unlabelled, digest " << labels.trainingDigest() << "\n";
  return os.str();
}

double StepMetrics::loss(const std::string& name) const {
  const auto it = losses.find(name);
  return it == losses.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

bool ProgressThrottle::due(const StepMetrics& m) {
  const auto now = std::chrono::steady_clock::now();
  const bool due = m.step == 1 || m.step == m.total_steps || !m.checkpoint.empty() || m.skipped ||
                   std::chrono::duration<double>(now - last_).count() >= period_s_;
  if (due) last_ = now;
  return due;
}

std::string formatMetrics(const StepMetrics& m) {
  std::ostringstream os;
  os << m.phase << " step " << m.step << "/" << m.total_steps << " | total " << std::setprecision(4)
     << m.total_loss;
  for (const char* name : LOSS_NAMES) {
    const auto it = m.losses.find(name);
    if (it != m.losses.end()) os << " " << name << " " << it->second;
  }
  os << " | lr " << std::setprecision(3) << m.lr << " | " << std::fixed << std::setprecision(1)
     << m.it_per_s << " it/s | ETA " << formatDuration(m.eta_seconds);
  if (m.skipped) os << " | SKIPPED (non-finite loss)";
  if (!m.checkpoint.empty()) os << " | saved " << m.checkpoint;
  return os.str();
}

struct Trainer::Impl {
  ExperimentConfig cfg;
  TrainerHooks hooks;
  std::shared_ptr<const DemoDataset> dataset;
  std::vector<std::size_t> labelled;
  std::vector<std::size_t> unlabelled;
  std::vector<std::size_t> training;  // labelled + unlabelled: the self-supervised pool
  std::set<std::size_t> training_set;

  std::unique_ptr<FrameStore> store;
  std::unique_ptr<TensorBuilder> builder;
  std::unique_ptr<BatchSampler> sampler;
  std::unique_ptr<TaskPairSource> task_pairs;
  std::unique_ptr<PseudoPairSource> pseudo_pairs;
  std::unique_ptr<Augmenter> augmenter;

  torch::Device device{torch::kCPU};
  Precision precision = Precision::Fp32;
  ModelIo io;
  OneShotModel model{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer;
  std::shared_ptr<WorkerGroup> group;  // data-parallel workers, if any

  std::int64_t step = 0;
  std::int64_t saved_step = -1;  // step of the last checkpoint written or resumed from
  bool resumed = false;
  double compute_seconds = 0.0;
  double collective_seconds = 0.0;  // the group's, at the end of the last step
  double ema_step_seconds = 0.0;
  int skipped_in_a_row = 0;

  void log(const std::string& msg) const {
    if (hooks.log) hooks.log(msg);
  }

  // This process writes the run files: the only one, or worker 0.
  bool writer() const { return !group || group->rank() == 0; }

  void setUp(const ExperimentConfig& config, const TrainerHooks& trainer_hooks) {
    config.validate();
    cfg = config;
    hooks = trainer_hooks;
    // Threads and seed are set once, here at the start (torch defaults to one thread per
    // physical core, which is 1 on 2-vCPU machines).
    torch::set_num_threads(config.threads);
    torch::manual_seed(config.seed);
    keepFreedHeapMemory();
    device = parseDevice(config.device);
    // Resolved here, so a bf16 asked for on a CPU without it stops before any work, and
    // config.yaml and the checkpoints record the arithmetic that ran (not "auto").
    if (!device.is_cpu() && cfg.precision == "bf16")
      throw ConfigError("precision: bf16 is CPU arithmetic (oneDNN); device is " + cfg.device);
    precision = device.is_cpu() ? resolvePrecision(cfg.precision) : Precision::Fp32;
    cfg.precision = precisionName(precision);
  }

  void init(const LabelSet& labels) {
    if (!dataset || dataset->numEpisodes() == 0)
      throw DataError("training needs a non-empty dataset");
    if (dataset->env() != cfg.env)
      throw ConfigError("config key 'env': '" + cfg.env + "' but the dataset is '" +
                        dataset->env() + "' (set env=" + dataset->env() + ")");
    if (!labels.env.empty() && labels.env != dataset->env())
      throw DataError("labels file " + cfg.labels_file + " is for env '" + labels.env +
                      "', the dataset for '" + dataset->env() + "'");
    const int num_tasks = numTasksForLabels(cfg.env, labels);
    labels.validate(*dataset, num_tasks);
    const std::string unpaired = labels.unpairedText(num_tasks);
    if (!unpaired.empty())
      log("warning: no labelled pair for " + unpaired +
          ": those tasks are learnt from their unlabelled demos only");

    std::vector<std::pair<std::size_t, int>> with_tasks;
    for (const auto& l : labels.labelled) {
      const auto e = static_cast<std::size_t>(dataset->findEpisode(l.file));
      labelled.push_back(e);
      with_tasks.emplace_back(e, l.task_id);
    }
    for (const auto& f : labels.unlabelled) {
      const long e = dataset->findEpisode(f);
      if (e < 0)
        throw DataError("labels file " + cfg.labels_file + ": " + f + " is not in the dataset");
      unlabelled.push_back(static_cast<std::size_t>(e));
    }
    for (auto e : labelled) training_set.insert(e);
    for (auto e : unlabelled) training_set.insert(e);
    training.assign(training_set.begin(), training_set.end());

    store = std::make_unique<FrameStore>(*dataset, cfg.model.image_size);
    io.image_size = store->size();
    io.action_dim = dataset->actionDim();
    io.discrete = dataset->discreteActions();
    io.num_classes = dataset->numActionClasses();
    if (cfg.model.conditioning == "task") io.num_tasks = num_tasks;
    builder = std::make_unique<TensorBuilder>(*store, cfg.model);
    sampler = std::make_unique<BatchSampler>(*dataset, cfg.seed);
    task_pairs = std::make_unique<TaskPairSource>(with_tasks);
    if (task_pairs->empty())
      throw DataError("labels file " + cfg.labels_file +
                      ": no task has two labelled training demos, so no pair can be drawn");
    if (cfg.loss.self_supervised_weight > 0 && training.size() < 2)
      throw DataError("self-supervised loss needs two training demos");
    if (cfg.loss.self_supervised_weight > 0 || cfg.loss.augment_labelled)
      augmenter = std::make_unique<Augmenter>(cfg.loss.augment);

    model = OneShotModel(cfg.model, io);
    model->to(device);
    model->setPrecision(precision);
    optimizer = std::make_unique<torch::optim::Adam>(
        model->parameters(),
        torch::optim::AdamOptions(cfg.optim.lr).weight_decay(cfg.optim.weight_decay));

    if (hooks.group) {
      group = hooks.group;
    } else if (hooks.distributed.enabled()) {
      group = joinWorkers(hooks.distributed, trainingIdentity(cfg, *dataset, labels));
      log(cfg.phase + ": worker " + std::to_string(group->rank()) + " of " +
          std::to_string(group->size()) + " joined at " + hooks.distributed.store);
    }
    if (group && cfg.optim.batch_size < group->size())
      throw ConfigError("config key 'optim.batch_size' (" + std::to_string(cfg.optim.batch_size) +
                        ") must be at least the number of workers (" +
                        std::to_string(group->size()) + "): each embeds a share of the batch");

    std::size_t verified = 0;  // bags without a content digest load too, unverified
    for (std::size_t i = 0; i < dataset->numEpisodes(); ++i)
      verified += dataset->episode(i).verified;
    log(cfg.phase + ": " + std::to_string(labelled.size()) + " labelled (" +
        std::to_string(task_pairs->tasks().size()) + " tasks with pairs), " +
        std::to_string(unlabelled.size()) + " unlabelled demos (" + std::to_string(verified) +
        " of " + std::to_string(dataset->numEpisodes()) +
        " bags verified by their content digest), images " + std::to_string(io.image_size) + "x" +
        std::to_string(io.image_size) + ", " + std::to_string(torch::get_num_threads()) +
        " threads, " + precisionName(precision));

    if (!cfg.run_dir.empty()) {
      std::error_code ec;
      if (writer()) fs::create_directories(cfg.run_dir, ec);
      if (writer() && !fs::is_directory(cfg.run_dir))
        throw CheckpointError("cannot create run_dir " + cfg.run_dir);
      if (cfg.resume) {
        // Every worker continues from the checkpoint worker 0 found.
        std::string latest = writer() ? latestCheckpoint(cfg.run_dir) : "";
        if (group) latest = group->agree("resume", latest);
        if (!latest.empty()) resumeFrom(latest);
      }
      if (writer()) saveExperimentConfig(cfg, (fs::path(cfg.run_dir) / RUN_CONFIG_FILE).string());
    }
    if (!resumed && !cfg.init_checkpoint.empty()) initFrom(cfg.init_checkpoint);
  }

  double lrAt(std::int64_t s) const {
    const OptimConfig& o = cfg.optim;
    if (s < o.warmup_steps) return o.lr * static_cast<double>(s + 1) / o.warmup_steps;
    if (!o.cosine_decay) return o.lr;
    const double span = std::max<std::int64_t>(1, cfg.steps - o.warmup_steps);
    const double p = std::min(1.0, static_cast<double>(s - o.warmup_steps) / span);
    return o.lr * (o.min_lr_ratio + (1.0 - o.min_lr_ratio) * 0.5 * (1.0 + std::cos(M_PI * p)));
  }

  // The demos of one step and where their rows of z are.
  struct StepBatch {
    std::vector<DemoInput> parts;  // [labelled a | pseudo a | ssl view 1 | ssl view 2]
    PairBatch lab, pse;
    std::vector<float> lab_hue, pse_hue;  // per pair (loss.hue_rotation); empty: none
    std::int64_t pse_z0 = 0, ssl_z0 = 0, ssl_n = 0;
  };

  // Every demo of this step goes through one embedding pass: fewer, larger convolutions are
  // faster on this CPU than several small ones. Labelled pairs come in same-task groups, so
  // the z(a) of a group are each other's InfoNCE positives and the b's need no embedding.
  StepBatch sampleBatch(std::int64_t s, bool pseudo, bool ssl, bool oracle) {
    const OptimConfig& O = cfg.optim;
    StepBatch b;
    std::int64_t z_rows = 0;
    {  // labelled pairs: imitation and InfoNCE
      b.lab = sampler->samplePairs(*task_pairs, O.batch_size, O.pairs_per_task, O.samples_per_pair,
                                   s, BatchSampler::LABELLED);
      std::vector<std::size_t> eps;
      for (const auto& p : b.lab.pairs) eps.push_back(p.a);
      if (!oracle) {
        if (cfg.loss.augment_labelled) {
          auto rng = sampler->generator(s, BatchSampler::LABELLED_AUGMENT);
          b.parts.push_back(builder->demos(eps, augmenter.get(), &rng));
        } else {
          b.parts.push_back(builder->demos(eps));
        }
        if (cfg.loss.hue_rotation > 0) {
          // One angle per task of the step: a task's pairs are each other's InfoNCE
          // positives, so they must keep one colour.
          std::map<int, std::size_t> group_of;  // task -> its angle, in order of appearance
          for (const auto& p : b.lab.pairs) group_of.emplace(p.task, group_of.size());
          auto rng = sampler->generator(s, BatchSampler::HUE);
          const auto angles = drawHueAngles(group_of.size(), cfg.loss.hue_rotation, rng);
          for (const auto& p : b.lab.pairs) b.lab_hue.push_back(angles[group_of.at(p.task)]);
          rotateDemoHue(b.parts.back(), b.lab_hue);
        }
      }
      z_rows += static_cast<std::int64_t>(eps.size());
    }
    if (pseudo) {
      b.pse = sampler->samplePairs(*pseudo_pairs, O.pseudo_batch_size, 1, O.samples_per_pair, s,
                                   BatchSampler::PSEUDO);
      std::vector<std::size_t> eps;
      for (const auto& p : b.pse.pairs) eps.push_back(p.a);
      b.parts.push_back(builder->demos(eps));
      if (cfg.loss.hue_rotation > 0) {
        auto rng = sampler->generator(s, BatchSampler::PSEUDO_HUE);
        b.pse_hue = drawHueAngles(b.pse.pairs.size(), cfg.loss.hue_rotation, rng);
        rotateDemoHue(b.parts.back(), b.pse_hue);
      }
      b.pse_z0 = z_rows;
      z_rows += static_cast<std::int64_t>(eps.size());
    }
    if (ssl) {
      const auto demos = sampler->sampleDemos(training, O.ssl_batch_size, s);
      auto rng = sampler->generator(s, BatchSampler::AUGMENT);
      b.parts.push_back(builder->demos(demos, augmenter.get(), &rng));
      b.parts.push_back(builder->demos(demos, augmenter.get(), &rng));
      b.ssl_z0 = z_rows;
      b.ssl_n = static_cast<std::int64_t>(demos.size());
    }
    return b;
  }

  // This worker's share of the step's losses, weighted and summed (each part also recorded
  // in `m`): the imitation samples [lab and pseudo] are split over the workers, each mean
  // scaled by the share of samples it covers; the InfoNCE terms, cheap on the gathered z, are
  // computed by every worker and scaled by 1 / workers. Summed over the workers, values and
  // gradients are those of the whole batch in one process (one worker: the whole batch).
  torch::Tensor lossOf(const StepBatch& b, const torch::Tensor& z, bool pseudo, bool contrastive,
                       bool ssl, StepMetrics& m) {
    const LossConfig& L = cfg.loss;
    const int rank = group ? group->rank() : 0, workers = group ? group->size() : 1;
    auto total = torch::zeros({}, torch::TensorOptions().device(device));
    const int64_t n_lab = static_cast<int64_t>(b.lab.sample_t.size());
    const int64_t n_pse = static_cast<int64_t>(b.pse.sample_t.size());
    const auto [a0, a1] = shardOf(n_lab, rank, workers);
    const auto [p0, p1] = shardOf(n_pse, rank, workers);
    m.losses["imitation"] = 0.0;
    if (pseudo) m.losses["pseudo_imitation"] = 0.0;
    if (a1 > a0 || p1 > p0) {  // one policy pass for labelled and pseudo samples
      std::vector<std::size_t> eps(b.lab.sample_episode.begin() + a0,
                                   b.lab.sample_episode.begin() + a1);
      std::vector<int> ts(b.lab.sample_t.begin() + a0, b.lab.sample_t.begin() + a1);
      std::vector<int64_t> z_index(b.lab.sample_pair.begin() + a0, b.lab.sample_pair.begin() + a1);
      eps.insert(eps.end(), b.pse.sample_episode.begin() + p0, b.pse.sample_episode.begin() + p1);
      ts.insert(ts.end(), b.pse.sample_t.begin() + p0, b.pse.sample_t.begin() + p1);
      for (auto i = p0; i < p1; ++i)
        z_index.push_back(b.pse_z0 + static_cast<int64_t>(b.pse.sample_pair[i]));
      auto states = builder->states(eps, ts);
      if (!b.lab_hue.empty() || !b.pse_hue.empty()) {
        std::vector<float> hues;
        if (!b.lab_hue.empty())
          appendSampleHues(b.lab, b.lab_hue, a0, a1, hues);
        else
          hues.resize(a1 - a0, 0.0f);
        if (!b.pse_hue.empty())
          appendSampleHues(b.pse, b.pse_hue, p0, p1, hues);
        else
          hues.resize(hues.size() + (p1 - p0), 0.0f);
        states = rotateHue(states, torch::tensor(hues, torch::kFloat));
      }
      states = states.to(device);
      const auto target = builder->actions(eps, ts).to(device);
      const auto zi = torch::tensor(z_index, torch::kLong).to(device);
      const auto out = model->act(states, z.index_select(0, zi));
      const int64_t n = a1 - a0;
      if (n > 0) {
        const auto l_im = imitationLoss(out.slice(0, 0, n), target.slice(0, 0, n), io.discrete) *
                          (static_cast<double>(n) / n_lab);
        total = total + l_im;
        m.losses["imitation"] = l_im.item<double>();
      }
      if (pseudo && p1 > p0) {
        const auto l_ps = imitationLoss(out.slice(0, n), target.slice(0, n), io.discrete) *
                          (static_cast<double>(p1 - p0) / n_pse);
        total = total + L.pseudo_pair_weight * l_ps;
        m.losses["pseudo_imitation"] = l_ps.item<double>();
      }
    }
    if (contrastive) {
      std::vector<int64_t> tasks;
      for (const auto& p : b.lab.pairs) tasks.push_back(p.task);
      const auto l_c = infoNce(z.slice(0, 0, static_cast<int64_t>(tasks.size())),
                               torch::tensor(tasks, torch::kLong), L.temperature) /
                       workers;
      total = total + L.contrastive_weight * l_c;
      m.losses["contrastive"] = l_c.item<double>();
    }
    if (ssl) {
      const auto p = model->project(z.slice(0, b.ssl_z0, b.ssl_z0 + 2 * b.ssl_n));
      const auto l_s = selfSupervisedInfoNce(p.slice(0, 0, b.ssl_n),
                                             p.slice(0, b.ssl_n, 2 * b.ssl_n), L.temperature) /
                       workers;
      total = total + L.self_supervised_weight * l_s;
      m.losses["self_supervised"] = l_s.item<double>();
    }
    return total;
  }

  // z of the step's demos (or of the oracle's task ids). With workers, each embeds its share
  // of the demos and the rows are gathered: `z` is then a leaf whose gradient, summed over
  // the workers, is sent back through this worker's own rows (`local`, from row `local_row`).
  struct Embedding {
    torch::Tensor z, local;
    int64_t local_row = 0;
  };
  Embedding embedStep(const StepBatch& b, bool oracle) {
    Embedding e;
    if (oracle) {
      std::vector<int64_t> tasks;
      for (const auto& p : b.lab.pairs) tasks.push_back(p.task);
      e.z = model->embedTasks(torch::tensor(tasks, torch::kLong).to(device));
      return e;
    }
    const DemoInput demos = concatDemoInputs(b.parts);
    if (!group) {
      e.z = model->embed(demoInputTo(demos, device));
      return e;
    }
    std::vector<int64_t> counts;
    for (int r = 0; r < group->size(); ++r) {
      const auto [r0, r1] = shardOf(demos.batchSize(), r, group->size());
      counts.push_back(r1 - r0);
    }
    const auto [r0, r1] = shardOf(demos.batchSize(), group->rank(), group->size());
    e.local = model->embed(demoInputTo(sliceDemoInput(demos, r0, r1), device));
    e.local_row = r0;
    e.z = group->allGatherRows(e.local, counts, "gathering z").requires_grad_(true);
    return e;
  }

  // Backward of this worker's share; with workers, dL/dz and then every parameter gradient
  // and the loss values are summed over them, so all take the same optimizer step.
  void backward(const torch::Tensor& total, const Embedding& e, StepMetrics& m) {
    optimizer->zero_grad();
    total.backward();
    if (!group) {
      m.total_loss = total.item<double>();
      return;
    }
    if (e.local.defined()) {
      std::vector<torch::Tensor> dz = {e.z.grad().defined() ? e.z.grad() : torch::zeros_like(e.z)};
      group->allReduceSum(dz, "summing dL/dz");
      e.local.backward(dz[0].slice(0, e.local_row, e.local_row + e.local.size(0)));
    }
    // A parameter without a gradient on any worker keeps none (Adam then leaves it alone, as
    // in one process): the flags are summed with the gradients.
    std::vector<torch::Tensor> params = model->parameters(), sums;
    torch::Tensor flags = torch::zeros({static_cast<int64_t>(params.size())});
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (params[i].grad().defined()) {
        flags[static_cast<int64_t>(i)] = 1.0;
      } else {
        params[i].mutable_grad() = torch::zeros_like(params[i]);
      }
      sums.push_back(params[i].mutable_grad());
    }
    std::vector<double> values = {total.item<double>()};
    for (const auto& [name, v] : m.losses) values.push_back(v);
    torch::Tensor losses = torch::tensor(values, torch::kDouble);
    sums.push_back(flags);
    sums.push_back(losses);
    group->allReduceSum(sums, "summing gradients");
    for (std::size_t i = 0; i < params.size(); ++i)
      if (flags[static_cast<int64_t>(i)].item<double>() == 0.0)
        params[i].mutable_grad() = torch::Tensor();
    m.total_loss = losses[0].item<double>();
    int64_t k = 1;
    for (auto& [name, v] : m.losses) v = losses[k++].item<double>();
  }

  // Clipping and the optimizer step; a non-finite loss or gradient skips the step (too many
  // in a row are an error).
  void applyGradients(std::int64_t s, StepMetrics& m) {
    const OptimConfig& O = cfg.optim;
    const double max_norm =
        O.grad_clip_norm > 0 ? O.grad_clip_norm : std::numeric_limits<double>::infinity();
    m.grad_norm = torch::nn::utils::clip_grad_norm_(model->parameters(), max_norm);
    if (std::isfinite(m.total_loss) && std::isfinite(m.grad_norm)) {
      optimizer->step();
      skipped_in_a_row = 0;
    } else {
      optimizer->zero_grad();
      m.skipped = true;
      if (++skipped_in_a_row >= MAX_SKIPPED_IN_A_ROW)
        throw LearningError(cfg.phase + ": " + std::to_string(MAX_SKIPPED_IN_A_ROW) +
                            " non-finite losses in a row at step " + std::to_string(s) +
                            " (lower optim.lr or set optim.grad_clip_norm)");
    }
  }

  StepMetrics doStep() {
    const auto t0 = Clock::now();
    model->train();
    const std::int64_t s = step;
    const double lr = lrAt(s);
    for (auto& group : optimizer->param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);

    const LossConfig& L = cfg.loss;
    const bool contrastive = L.contrastive_weight > 0;
    const bool ssl = L.self_supervised_weight > 0;
    const bool pseudo = pseudo_pairs && L.pseudo_pair_weight > 0;
    // The oracle: z of a labelled pair is the embedding of its task id, not of demo a.
    const bool oracle = cfg.model.conditioning == "task";

    const StepBatch b = sampleBatch(s, pseudo, ssl, oracle);
    const Embedding e = embedStep(b, oracle);
    StepMetrics m;
    backward(lossOf(b, e.z, pseudo, contrastive, ssl, m), e, m);
    applyGradients(s, m);
    ++step;

    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    compute_seconds += dt;
    ema_step_seconds = ema_step_seconds == 0 ? dt : 0.9 * ema_step_seconds + 0.1 * dt;
    m.step = step;
    m.total_steps = cfg.steps;
    m.phase = cfg.phase;
    m.lr = lr;
    m.step_seconds = dt;
    m.it_per_s = 1.0 / ema_step_seconds;
    m.eta_seconds = std::max<std::int64_t>(0, cfg.steps - step) * ema_step_seconds;
    m.compute_seconds = compute_seconds;
    if (group) {  // includes the last step's agreement to go on
      m.communication_seconds = group->collectiveSeconds() - collective_seconds;
      collective_seconds = group->collectiveSeconds();
    }
    return m;
  }

  CheckpointMeta meta() const {
    CheckpointMeta meta;
    meta.step = step;
    meta.config = cfg;
    meta.io = io;
    meta.dataset_fingerprint = dataset->fingerprint();
    meta.labels_file = cfg.labels_file;
    meta.git_commit = hooks.git_commit;
    meta.seed = cfg.seed;
    meta.compute_seconds = compute_seconds;
    return meta;
  }

  std::string save(const std::string& run_dir) {
    const std::string dir = run_dir.empty() ? cfg.run_dir : run_dir;
    if (dir.empty()) throw CheckpointError("cannot save a checkpoint: run_dir is unset");
    const std::string written = writeCheckpoint(dir, meta(), model, optimizer.get());
    if (dir == cfg.run_dir) saved_step = step;
    pruneCheckpoints(dir, cfg.keep_checkpoints);
    return written;
  }

  // The checkpoint's meta, after checking that its model can continue in this run.
  CheckpointMeta compatibleMeta(const std::string& dir) const {
    const CheckpointMeta m = readCheckpointMeta(dir);
    if (m.config.model != cfg.model)
      throw CheckpointError("checkpoint " + dir +
                            ": its model config differs from this run's (use a new run_dir)");
    if (m.io.image_size != io.image_size || m.io.discrete != io.discrete ||
        m.io.action_dim != io.action_dim || m.io.num_classes != io.num_classes ||
        m.io.num_tasks != io.num_tasks)
      throw CheckpointError("checkpoint " + dir + ": image size or action space differ");
    if (!m.dataset_fingerprint.empty() && m.dataset_fingerprint != dataset->fingerprint())
      throw CheckpointError("checkpoint " + dir + " was trained on dataset " +
                            m.dataset_fingerprint + ", this run's is " + dataset->fingerprint());
    return m;
  }

  // Weights only: the optimizer, the step and the compute time start afresh.
  void initFrom(const std::string& path) {
    const std::string dir = resolveCheckpoint(path);
    compatibleMeta(dir);
    loadModelState(dir, model);
    model->to(device);
    log(cfg.phase + ": weights from " + dir);
  }

  void resumeFrom(const std::string& path) {
    const std::string dir = resolveCheckpoint(path);
    const CheckpointMeta m = compatibleMeta(dir);
    loadModelState(dir, model);
    model->to(device);
    if (fs::exists(fs::path(dir) / "optim.pt")) {
      loadOptimizerState(dir, *optimizer);
    } else {
      log("warning: " + dir + " has no optimizer state; Adam restarts");
    }
    step = m.step;
    compute_seconds = m.compute_seconds;
    saved_step = step;
    resumed = true;
    ema_step_seconds = 0;
    log(cfg.phase + ": resumed from " + dir + " at step " + std::to_string(step));
  }

  // metrics.csv: a header, then one row every metrics_every steps. After a resume, rows
  // past the resumed step (written by the killed run) are dropped so the curve is clean.
  std::ofstream openCsv() const {
    const fs::path path = fs::path(cfg.run_dir) / "metrics.csv";
    std::string header = "step,phase,compute_seconds,lr,total_loss";
    for (const char* name : LOSS_NAMES) header += std::string(",") + name;
    header += ",grad_norm,it_per_s,skipped";
    std::vector<std::string> kept;
    if (fs::exists(path)) {
      std::ifstream in(path);
      std::string line;
      bool first = true;
      while (std::getline(in, line)) {
        if (first) {
          first = false;
          continue;
        }
        if (line.empty()) continue;
        const long row_step = std::atol(line.substr(0, line.find(',')).c_str());
        if (row_step <= step) kept.push_back(line);
      }
    }
    std::ofstream out(path, std::ios::trunc);
    out << header << "\n";
    for (const auto& line : kept) out << line << "\n";
    return out;
  }

  void writeCsvRow(std::ofstream& out, const StepMetrics& m) const {
    out << m.step << "," << m.phase << "," << m.compute_seconds << "," << m.lr << ","
        << m.total_loss;
    for (const char* name : LOSS_NAMES) {
      out << ",";
      const auto it = m.losses.find(name);
      if (it != m.losses.end()) out << it->second;
    }
    out << "," << m.grad_norm << "," << m.it_per_s << "," << (m.skipped ? 1 : 0) << "\n";
    out.flush();
  }

  void plot() const {
    if (cfg.run_dir.empty()) return;
    const std::string script = findScript(cfg.plot_script, "plot_losses.py");
    if (script.empty()) {
      if (cfg.plot_script != "none") log("loss plot skipped: scripts/plot_losses.py not found");
      return;
    }
    const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const fs::path run(cfg.run_dir);
    const auto [status, output] = runCommand(
        python + " " + shellQuote(script) + " " + shellQuote((run / "metrics.csv").string()) + " " +
        shellQuote((run / "loss_curves.png").string()) + " 2>&1");
    if (status != 0) {
      log("loss plot failed (" + script + "): " + output);
    } else {
      log("loss curves: " + (run / "loss_curves.png").string());
    }
  }
};

Trainer::Trainer(const ExperimentConfig& config, const TrainerHooks& hooks)
    : impl_(std::make_unique<Impl>()) {
  impl_->setUp(config, hooks);
  if (config.dataset_dir.empty()) throw ConfigError("config key 'dataset_dir' is unset");
  if (config.labels_file.empty()) throw ConfigError("config key 'labels_file' is unset");
  impl_->dataset = std::make_shared<DemoDataset>(
      DemoDataset::load(config.dataset_dir, robotLoadOptions(config.robot_file)));
  impl_->init(LabelSet::load(config.labels_file));
}

Trainer::Trainer(const ExperimentConfig& config, std::shared_ptr<const DemoDataset> dataset,
                 const LabelSet& labels, const TrainerHooks& hooks)
    : impl_(std::make_unique<Impl>()) {
  impl_->setUp(config, hooks);
  impl_->dataset = std::move(dataset);
  impl_->init(labels);
}

Trainer::~Trainer() = default;

StepMetrics Trainer::step() { return impl_->doStep(); }

void Trainer::run(const std::function<bool(const StepMetrics&)>& keep_going) {
  Impl& im = *impl_;
  const bool files = !im.cfg.run_dir.empty() && im.writer();
  std::ofstream csv;
  if (files) csv = im.openCsv();
  while (im.step < im.cfg.steps) {
    StepMetrics m = im.doStep();
    if (files && (m.step % im.cfg.metrics_every == 0 || m.step == im.cfg.steps))
      im.writeCsvRow(csv, m);
    if (files && im.cfg.checkpoint_every > 0 && m.step % im.cfg.checkpoint_every == 0)
      m.checkpoint = im.save("");
    bool stop = keep_going && !keep_going(m);
    if (im.group) {  // one worker stopping stops all, after the same step
      std::vector<torch::Tensor> flag = {torch::full({1}, stop ? 1.0 : 0.0)};
      im.group->allReduceSum(flag, "agreeing to go on");
      stop = flag[0].item<double>() > 0;
    }
    if (stop) {
      im.log(im.cfg.phase + ": stopped at step " + std::to_string(m.step));
      break;
    }
  }
  if (files && im.saved_step != im.step) im.save("");
  if (im.writer()) im.plot();
}

std::string Trainer::saveCheckpoint(const std::string& run_dir) const {
  return impl_->save(run_dir);
}

void Trainer::resume(const std::string& checkpoint) { impl_->resumeFrom(checkpoint); }

void Trainer::setPseudoPairs(std::vector<std::pair<std::size_t, std::size_t>> pairs) {
  if (impl_->cfg.model.conditioning == "task" && !pairs.empty())
    throw ConfigError(
        "model.conditioning task (the oracle) trains on labelled demos only: no pseudo-pairs");
  for (const auto& [a, b] : pairs)
    if (!impl_->training_set.count(a) || !impl_->training_set.count(b))
      throw DataError("pseudo-pair (" + std::to_string(a) + ", " + std::to_string(b) +
                      ") is not a pair of training demos");
  impl_->pseudo_pairs = std::make_unique<PseudoPairSource>(std::move(pairs));
  if (impl_->pseudo_pairs->empty()) impl_->pseudo_pairs.reset();
}

std::vector<float> Trainer::embed(const std::vector<std::size_t>& episodes) const {
  std::vector<std::size_t> which = episodes;
  if (which.empty()) {
    which.resize(impl_->dataset->numEpisodes());
    std::iota(which.begin(), which.end(), 0);
  }
  for (std::size_t e : which)
    if (e >= impl_->dataset->numEpisodes()) throw DataError("embed: episode index out of range");
  return embedEpisodes(impl_->model, *impl_->builder, which, impl_->device);
}

int Trainer::embeddingDim() const { return impl_->cfg.model.embedding_dim; }
std::int64_t Trainer::currentStep() const { return impl_->step; }
const ExperimentConfig& Trainer::config() const { return impl_->cfg; }
const DemoDataset& Trainer::dataset() const { return *impl_->dataset; }
const std::vector<std::size_t>& Trainer::labelledEpisodes() const { return impl_->labelled; }
const std::vector<std::size_t>& Trainer::unlabelledEpisodes() const { return impl_->unlabelled; }

}  // namespace ssosil_learning
