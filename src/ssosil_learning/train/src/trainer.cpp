// The Trainer's public calls, forwarding to its Impl, and its set-up and run loop.
#include "ssosil_learning/train/trainer.h"

#include <torch/torch.h>

#include <filesystem>
#include <numeric>
#include <sstream>

#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/distributed/worker_group.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/train/batch_sampler.h"
#include "ssosil_learning/util/cpu_share.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/process_heap.h"
#include "trainer_impl.h"

namespace ssosil_learning {

namespace fs = std::filesystem;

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

void Trainer::Impl::setUp(const ExperimentConfig& config, const TrainerHooks& trainer_hooks) {
  config.validate();
  cfg = config;
  hooks = trainer_hooks;
  // Threads and seed are set once, here at the start (torch defaults to one thread per
  // physical core, which is 1 on 2-vCPU machines).
  torch::set_num_threads(config.threads);
  const std::string crowded = oversubscriptionWarningNow(config.threads);
  if (!crowded.empty()) log("warning: " + crowded);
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

void Trainer::Impl::init(const LabelSet& labels) {
  if (!dataset || dataset->numEpisodes() == 0)
    throw DataError("training needs a non-empty dataset");
  if (dataset->env() != cfg.env)
    throw ConfigError("config key 'env': '" + cfg.env + "' but the dataset is '" + dataset->env() +
                      "' (set env=" + dataset->env() + ")");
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
                      ") must be at least the number of workers (" + std::to_string(group->size()) +
                      "): each embeds a share of the batch");

  std::size_t verified = 0;  // bags without a content digest load too, unverified
  for (std::size_t i = 0; i < dataset->numEpisodes(); ++i) verified += dataset->episode(i).verified;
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
