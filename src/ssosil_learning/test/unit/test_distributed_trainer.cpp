// Data-parallel training (c10d, Gloo): workers are this test binary started again in worker
// mode (SSOSIL_TEST_WORKER set), each training the tiny synthetic set with its rank.
#include <gtest/gtest.h>
#include <ssosil_testing/free_port.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/pipeline/pipeline.h"
#include "ssosil_learning/relabel/relabeler.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"
#include "synthetic_data.h"

namespace ssosil_learning {
namespace {

namespace fs = std::filesystem;
using testing_data::makeSynthetic;
using testing_data::SyntheticSpec;

// What a worker trains. "demo": continuous actions, demo conditioning, InfoNCE, the
// self-supervised loss and pseudo-pairs; "oracle": discrete actions, task conditioning.
struct WorkerRun {
  std::string variant = "demo";
  int steps = 4;
  double lr = 3e-3;
  std::string run_dir;     // with checkpoints every 2 steps when set
  unsigned data_seed = 1;  // of the synthetic demos
};

testing_data::Synthetic dataOf(const WorkerRun& run) {
  SyntheticSpec spec;
  spec.discrete = run.variant == "oracle";
  spec.labelled_fraction = 0.5;
  spec.seed = run.data_seed;
  return makeSynthetic(spec);
}

ExperimentConfig configOf(const WorkerRun& run) {
  ExperimentConfig c = testing_data::tinyConfig();
  c.steps = run.steps;
  c.optim.lr = run.lr;
  c.optim.warmup_steps = 2;
  c.optim.pseudo_batch_size = 8;
  if (run.variant == "oracle") {
    c.model.conditioning = "task";
    c.loss.contrastive_weight = 0;  // the oracle has no demo embedding to contrast
  } else {
    c.loss.self_supervised_weight = 0.5;
  }
  c.run_dir = run.run_dir;
  c.checkpoint_every = run.run_dir.empty() ? 0 : 2;
  return c;
}

// Trains `run` (as worker `options.rank` when distributed) and writes a checkpoint to `out`.
// `die_at` > 0: exits abruptly right after that step, like a killed process; < 0: writes the
// initial parameters, without a step.
void train(const WorkerRun& run, const DistributedOptions& options, const std::string& out,
           int die_at = 0) {
  const auto data = dataOf(run);
  TrainerHooks hooks;
  hooks.distributed = options;
  hooks.log = [&](const std::string& m) {
    std::cerr << "[worker " << options.rank << "] " << m << "\n";
  };
  Trainer trainer(configOf(run), data.dataset, data.labels, hooks);
  if (run.variant != "oracle") {  // perfect pseudo-pairs: the true tasks stand in for a kNN
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (auto a : trainer.unlabelledEpisodes())
      for (auto b : trainer.unlabelledEpisodes())
        if (a != b && data.tasks[a] == data.tasks[b]) pairs.emplace_back(a, b);
    trainer.setPseudoPairs(pairs);
  }
  if (die_at >= 0)
    trainer.run([&](const StepMetrics& m) {
      if (die_at > 0 && m.step == die_at) std::_Exit(9);
      return true;
    });
  if (!out.empty()) trainer.saveCheckpoint(out);
}

// teacher -> relabel (each unlabelled demo paired with itself, so the pairs do not hang on
// near-ties of a barely trained encoder) -> student, in `dir`.
PipelineResult runPipeline(const std::string& dir, const DistributedOptions& options) {
  WorkerRun run;
  const auto data = dataOf(run);
  ExperimentConfig cfg = configOf(run);
  cfg.run_dir.clear();
  PipelineOptions o;
  o.dir = dir;
  o.rounds = 1;
  o.k = 2;
  o.selection = "self";
  o.teacher_steps = 4;
  o.student_steps = 3;
  o.report_ks = {1};
  PipelineHooks hooks;
  hooks.distributed = options;
  hooks.log = [&](const std::string& m) {
    std::cerr << "[worker " << options.rank << "] " << m << "\n";
  };
  hooks.true_tasks = [&](const DemoDataset&) { return data.tasks; };
  return Pipeline(cfg, o, data.dataset, data.labels, hooks).run();
}

// One relabel (kNN, k 3, `index`) of the synthetic set with the teacher in `teacher_dir`,
// written under `out_dir`; shared by the workers of `group` when set.
RelabelResult relabelWith(const std::string& teacher_dir, const std::string& out_dir,
                          const std::string& index, std::shared_ptr<WorkerGroup> group) {
  const auto data = dataOf(WorkerRun{});
  RelabelRequest request;
  request.k = 3;
  request.index = index;
  request.ivf_lists = 4;
  request.ivf_probe = 4;
  request.threads = 1;
  request.out_dir = out_dir + "/relabel_round_1";
  request.teacher_checkpoint = teacher_dir;
  RelabelHooks hooks;
  hooks.true_tasks = [&](const DemoDataset&) { return data.tasks; };
  hooks.group = std::move(group);
  return relabel(request, *data.dataset, data.labels, hooks);
}

std::string pairsText(const RelabelResult& r) {
  std::ostringstream os;
  for (const auto& [a, b] : r.pairs) os << a << "," << b << "\n";
  return os.str();
}

// Worker mode: the options come from the environment.
int workerMain() {
  auto env = [](const char* name) {
    const char* v = std::getenv(name);
    return std::string(v ? v : "");
  };
  WorkerRun run;
  run.variant = env("SSOSIL_TEST_VARIANT");
  run.steps = std::stoi(env("SSOSIL_TEST_STEPS"));
  run.lr = std::stod(env("SSOSIL_TEST_LR"));
  run.run_dir = env("SSOSIL_TEST_RUN_DIR");
  run.data_seed = static_cast<unsigned>(std::stoul(env("SSOSIL_TEST_DATA_SEED")));
  DistributedOptions o;
  o.rank = std::stoi(env("SSOSIL_TEST_WORKER"));
  o.workers = std::stoi(env("SSOSIL_TEST_WORKERS"));
  o.store = env("SSOSIL_TEST_STORE");
  o.timeout_s = 20;
  try {
    if (run.variant == "pipeline") {
      runPipeline(run.run_dir, o);
    } else if (run.variant.rfind("relabel_", 0) == 0) {  // relabel_<index>, teacher in run_dir
      const RelabelResult r = relabelWith(run.run_dir, env("SSOSIL_TEST_OUT"),
                                          run.variant.substr(8), joinWorkers(o, "relabel"));
      std::ofstream(env("SSOSIL_TEST_OUT") + ".pairs") << pairsText(r);
    } else {
      train(run, o, env("SSOSIL_TEST_OUT"), std::stoi(env("SSOSIL_TEST_DIE_AT")));
    }
  } catch (const std::exception& e) {
    std::cerr << "worker " << o.rank << " error: " << e.what() << std::endl;
    return 3;
  }
  return 0;
}

std::string selfPath() { return fs::read_symlink("/proc/self/exe").string(); }

using ssosil_testing::freePort;

struct Workers {
  int status[2] = {-1, -1};
  std::string log[2];
};

// Starts workers 0 and 1 at once and waits for both; `runs[r]` and `die_at[r]` per worker.
Workers startTwo(const fs::path& dir, const WorkerRun runs[2], const std::string& store,
                 const int die_at[2] = nullptr) {
  std::ostringstream cmd;
  for (int r = 0; r < 2; ++r) {
    cmd << "SSOSIL_TEST_WORKER=" << r << " SSOSIL_TEST_WORKERS=2 SSOSIL_TEST_STORE=" << store
        << " SSOSIL_TEST_VARIANT=" << runs[r].variant << " SSOSIL_TEST_STEPS=" << runs[r].steps
        << " SSOSIL_TEST_LR=" << runs[r].lr << " SSOSIL_TEST_RUN_DIR=" << runs[r].run_dir
        << " SSOSIL_TEST_DATA_SEED=" << runs[r].data_seed
        << " SSOSIL_TEST_OUT=" << (dir / ("worker" + std::to_string(r))).string()
        << " SSOSIL_TEST_DIE_AT=" << (die_at ? die_at[r] : 0) << " " << shellQuote(selfPath())
        << " > " << (dir / ("log" + std::to_string(r))).string() << " 2>&1";
    cmd << (r == 0 ? " & p0=$!; " : "; s1=$?; wait $p0; echo \"$? $s1\"");
  }
  const auto [status, output] = runCommand("bash -c " + shellQuote(cmd.str()));
  Workers w;
  std::istringstream(output) >> w.status[0] >> w.status[1];
  for (int r = 0; r < 2; ++r) {
    std::ifstream in(dir / ("log" + std::to_string(r)));
    w.log[r].assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return w;
}

torch::Tensor paramsOf(const std::string& checkpoint) {
  const std::string dir = resolveCheckpoint(checkpoint);
  const CheckpointMeta meta = readCheckpointMeta(dir);
  OneShotModel model(meta.config.model, meta.io);
  loadModelState(dir, model);
  std::vector<torch::Tensor> flat;
  for (const auto& p : model->parameters()) flat.push_back(p.detach().reshape({-1}));
  return torch::cat(flat);
}

class DistributedTrainer : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ssosil_test_distributed_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

class DistributedVariant : public DistributedTrainer,
                           public ::testing::WithParamInterface<std::string> {};

TEST_P(DistributedVariant, TwoWorkersTakeTheStepsOfOneProcess) {
  WorkerRun run;
  run.variant = GetParam();
  const WorkerRun runs[2] = {run, run};
  const Workers w = startTwo(dir_, runs, "127.0.0.1:" + std::to_string(freePort()));
  ASSERT_EQ(w.status[0], 0) << w.log[0];
  ASSERT_EQ(w.status[1], 0) << w.log[1];
  train(run, DistributedOptions{}, (dir_ / "single").string());

  const torch::Tensor single = paramsOf((dir_ / "single").string());
  const torch::Tensor two = paramsOf((dir_ / "worker0").string());
  const torch::Tensor other = paramsOf((dir_ / "worker1").string());
  EXPECT_TRUE(torch::equal(two, other)) << "the workers hold different parameters";
  EXPECT_LT((two - single).abs().max().item<double>(), 1e-5)
      << "largest parameter difference to one process";
  // The comparison is not vacuous: training moved the parameters.
  train(run, DistributedOptions{}, (dir_ / "untrained").string(), -1);
  EXPECT_GT((single - paramsOf((dir_ / "untrained").string())).abs().max().item<double>(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Variants, DistributedVariant, ::testing::Values("demo", "oracle"));

TEST(DistributedOptions, RefusesARankOrWorldSizeOutOfRange) {
  DistributedOptions o;
  o.workers = 2;
  o.rank = 2;
  try {
    o.validate();
    FAIL() << "rank 2 of 2 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rank must be in [0, 1]"), std::string::npos) << e.what();
  }
  o.rank = -1;
  EXPECT_THROW(o.validate(), ConfigError);
  o.rank = 0;
  o.workers = 0;
  EXPECT_THROW(o.validate(), ConfigError);
  o.workers = 2;
  for (const char* bad : {"localhost", "host:0", "host:99999", ":29500", "file:"}) {
    o.store = bad;
    EXPECT_THROW(o.validate(), ConfigError) << bad;
  }
  o.store = "file:/tmp/x";
  EXPECT_NO_THROW(o.validate());
  // The trainer refuses before it waits for anyone.
  o.rank = 5;
  const auto data = makeSynthetic(SyntheticSpec{});
  TrainerHooks hooks;
  hooks.distributed = o;
  EXPECT_THROW(Trainer(testing_data::tinyConfig(), data.dataset, data.labels, hooks), ConfigError);
}

TEST(DistributedOptions, AStoreThatDoesNotAnswerIsAClearErrorNotAHang) {
  DistributedOptions o;
  o.workers = 2;
  o.rank = 1;  // a client: worker 0 never comes
  o.store = "127.0.0.1:" + std::to_string(freePort());
  o.timeout_s = 1;
  const auto data = makeSynthetic(SyntheticSpec{});
  TrainerHooks hooks;
  hooks.distributed = o;
  try {
    Trainer trainer(testing_data::tinyConfig(), data.dataset, data.labels, hooks);
    FAIL() << "joined a store nobody serves";
  } catch (const LearningError& e) {
    EXPECT_NE(std::string(e.what()).find("no rendezvous at store " + o.store), std::string::npos)
        << e.what();
  }
}

TEST_F(DistributedTrainer, WorkersWithDifferentConfigsAreRefusedNamingTheDifference) {
  WorkerRun a, b;
  b.lr = 1e-3;
  const WorkerRun runs[2] = {a, b};
  // Through a FileStore this time.
  const Workers w = startTwo(dir_, runs, "file:" + (dir_ / "store").string());
  for (int r = 0; r < 2; ++r) {
    EXPECT_NE(w.status[r], 0) << w.log[r];
    EXPECT_NE(w.log[r].find("refused"), std::string::npos) << w.log[r];
    EXPECT_NE(w.log[r].find("optim.lr: 0.001"), std::string::npos) << w.log[r];
  }
  EXPECT_FALSE(fs::exists(dir_ / "worker0"));
}

TEST_F(DistributedTrainer, WorkersWithDifferentDatasetsAreRefusedNamingTheDifference) {
  WorkerRun a, b;
  b.data_seed = 2;  // other demos: another fingerprint
  const WorkerRun runs[2] = {a, b};
  const Workers w = startTwo(dir_, runs, "127.0.0.1:" + std::to_string(freePort()));
  for (int r = 0; r < 2; ++r) {
    EXPECT_NE(w.status[r], 0) << w.log[r];
    EXPECT_NE(w.log[r].find("refused"), std::string::npos) << w.log[r];
    EXPECT_NE(w.log[r].find("dataset_fingerprint"), std::string::npos) << w.log[r];
  }
}

TEST_F(DistributedTrainer, AKilledWorkerStopsTheOtherAndARelaunchResumes) {
  WorkerRun run;
  run.steps = 6;
  run.run_dir = (dir_ / "run").string();
  const WorkerRun runs[2] = {run, run};
  const int die_at[2] = {0, 3};  // worker 1 dies after step 3; the checkpoint of step 2 stays
  const Workers killed = startTwo(dir_, runs, "127.0.0.1:" + std::to_string(freePort()), die_at);
  EXPECT_EQ(killed.status[1], 9);
  EXPECT_NE(killed.status[0], 0) << killed.log[0];
  EXPECT_NE(killed.log[0].find("relaunch all workers to resume"), std::string::npos)
      << killed.log[0];
  EXPECT_EQ(readCheckpointMeta(resolveCheckpoint(run.run_dir)).step, 2);

  const Workers again = startTwo(dir_, runs, "127.0.0.1:" + std::to_string(freePort()));
  ASSERT_EQ(again.status[0], 0) << again.log[0];
  ASSERT_EQ(again.status[1], 0) << again.log[1];
  for (int r = 0; r < 2; ++r)
    EXPECT_NE(again.log[r].find("at step 2"), std::string::npos) << "resumed: " << again.log[r];
  EXPECT_EQ(readCheckpointMeta(resolveCheckpoint(run.run_dir)).step, 6);
  // The same parameters as one process that was never interrupted.
  WorkerRun straight = run;
  straight.run_dir = (dir_ / "straight").string();
  train(straight, DistributedOptions{}, "");
  const double diff =
      (paramsOf(run.run_dir) - paramsOf(straight.run_dir)).abs().max().item<double>();
  EXPECT_LT(diff, 1e-5);
}

class ShardedRelabel : public DistributedTrainer,
                       public ::testing::WithParamInterface<std::string> {};

TEST_P(ShardedRelabel, TwoWorkersMakeThePairsOfOneProcess) {
  // A teacher that tells the tasks apart, so the neighbours are not near-ties.
  WorkerRun teacher;
  teacher.steps = 60;
  teacher.run_dir = (dir_ / "teacher").string();
  train(teacher, DistributedOptions{}, "");
  const RelabelResult one =
      relabelWith(teacher.run_dir, (dir_ / "one").string(), GetParam(), nullptr);
  ASSERT_FALSE(one.pairs.empty());

  WorkerRun run;
  run.variant = "relabel_" + GetParam();
  run.run_dir = teacher.run_dir;
  const WorkerRun runs[2] = {run, run};
  const Workers w = startTwo(dir_, runs, "127.0.0.1:" + std::to_string(freePort()));
  ASSERT_EQ(w.status[0], 0) << w.log[0];
  ASSERT_EQ(w.status[1], 0) << w.log[1];
  for (int r = 0; r < 2; ++r) {
    std::ifstream in(dir_ / ("worker" + std::to_string(r) + ".pairs"));
    const std::string pairs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(pairs, pairsText(one)) << "worker " << r;
  }
  // Worker 0 wrote the round, the same file a single process writes.
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(read(dir_ / "worker0" / "relabel_round_1" / "pseudo_pairs.csv"),
            read(dir_ / "one" / "relabel_round_1" / "pseudo_pairs.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "worker1" / "relabel_round_1")) << "worker 1 wrote files";
}

INSTANTIATE_TEST_SUITE_P(Indexes, ShardedRelabel, ::testing::Values("flat", "ivf"));

TEST_F(DistributedTrainer, TwoWorkersRunThePipelineOfOneProcess) {
  WorkerRun run;
  run.variant = "pipeline";
  run.run_dir = (dir_ / "two").string();
  const WorkerRun runs[2] = {run, run};
  const Workers w = startTwo(dir_, runs, "127.0.0.1:" + std::to_string(freePort()));
  ASSERT_EQ(w.status[0], 0) << w.log[0];
  ASSERT_EQ(w.status[1], 0) << w.log[1];
  // Worker 1 trained both phases and took its share of the relabel; worker 0 wrote the files.
  EXPECT_NE(w.log[1].find("teacher: worker 1 from step 0"), std::string::npos) << w.log[1];
  EXPECT_NE(w.log[1].find("relabel_round_1: worker 1 embedded and searched its share"),
            std::string::npos)
      << w.log[1];
  EXPECT_NE(w.log[1].find("student_1: worker 1 from step 0"), std::string::npos) << w.log[1];
  EXPECT_EQ(w.log[1].find(" -> " + (dir_ / "two" / "relabel_round_1").string()), std::string::npos)
      << w.log[1];
  EXPECT_NE(w.log[0].find(" -> " + (dir_ / "two" / "relabel_round_1").string()), std::string::npos)
      << w.log[0];
  const PipelineResult one = runPipeline((dir_ / "one").string(), DistributedOptions{});
  ASSERT_TRUE(one.complete);
  std::ifstream summary(dir_ / "two" / "pipeline.yaml");
  const std::string text((std::istreambuf_iterator<char>(summary)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("status: complete"), std::string::npos) << text;
  for (const char* phase : {"teacher", "student_1"})
    EXPECT_LT(
        (paramsOf((dir_ / "two" / phase).string()) - paramsOf((dir_ / "one" / phase).string()))
            .abs()
            .max()
            .item<double>(),
        1e-5)
        << phase;
}

}  // namespace
}  // namespace ssosil_learning

int main(int argc, char** argv) {
  if (std::getenv("SSOSIL_TEST_WORKER")) return ssosil_learning::workerMain();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
