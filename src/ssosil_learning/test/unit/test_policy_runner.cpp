// PolicyRunner: conditioning and acting exactly as the trainer embeds demos and builds
// states, and refusing bad checkpoints and demos with a clear typed error while keeping the
// previous conditioning.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "bag_fixtures.h"
#include "ssosil_learning/data/demo_dataset.h"
#include "ssosil_learning/data/frame_store.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/model/batch_tensors.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/model/precision.h"
#include "ssosil_learning/policy/policy_runner.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "synthetic_data.h"

using namespace ssosil_learning;
namespace fs = std::filesystem;
using test::FixtureEpisode;
using test::writeDemoBag;

namespace {

// Demo bags of one env: `tasks` tasks x `per_task` demos, 16x16, 6 steps; labels make
// every task a training task (the others of the env are held out, with no demos).
struct BagSet {
  std::string dir;
  std::string labels;
  std::vector<std::string> files;
};

BagSet writeBagSet(const std::string& dir, const std::string& env, int tasks, int per_task) {
  fs::create_directories(dir);
  BagSet set;
  set.dir = dir;
  LabelSet labels;
  labels.env = env;
  for (int t = 0; t < tasks; ++t) {
    for (int d = 0; d < per_task; ++d) {
      FixtureEpisode e;
      e.env = env;
      e.task_id = t;
      e.seed = static_cast<std::uint32_t>(100 * t + d);
      e.width = e.height = 16;
      e.steps = 6;
      char name[64];
      std::snprintf(name, sizeof(name), "%s_task%02d_seed%06u.bag", env.c_str(), t, e.seed);
      writeDemoBag(dir + "/" + name, e);
      set.files.push_back(name);
      labels.labelled.push_back({name, t});
    }
  }
  for (int t = tasks; t < numTasksForEnv(env); ++t) labels.held_out_tasks.push_back(t);
  set.labels = dir + "/labels.yaml";
  labels.save(set.labels);
  return set;
}

ExperimentConfig tinyEnvConfig(const std::string& env, const BagSet& bags, const std::string& run) {
  ExperimentConfig c = testing_data::tinyConfig();
  c.env = env;
  c.steps = 15;
  c.dataset_dir = bags.dir;
  c.labels_file = bags.labels;
  c.run_dir = run;
  c.resume = false;
  c.optim.batch_size = 8;
  if (env == "pinpad") {
    c.model.frame_stack = 1;
    c.model.demo_encoder = "transformer";
    c.model.image_size = 16;
  } else {
    c.model.conv_film = true;
    c.model.image_size = 8;  // the 16x16 bags are resized, as the trainer does
    c.model.conv_strides = {2, 1, 1, 1, 1};
  }
  return c;
}

class PolicyRunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new test::TempDir();
    pm_ = writeBagSet(tmp_->file("pm"), "pointmass", 3, 3);
    pp_ = writeBagSet(tmp_->file("pp"), "pinpad", 2, 2);
    pm_run_ = tmp_->file("run_pm");
    pp_run_ = tmp_->file("run_pp");
    {
      Trainer t(tinyEnvConfig("pointmass", pm_, pm_run_));
      t.run({});
    }
    {
      Trainer t(tinyEnvConfig("pinpad", pp_, pp_run_));
      t.run({});
    }
  }
  static void TearDownTestSuite() {
    delete tmp_;
    tmp_ = nullptr;
  }

  static PolicyRunnerConfig config(const std::string& checkpoint, const std::string& env = "") {
    PolicyRunnerConfig c;
    c.checkpoint = checkpoint;
    c.env = env;
    c.threads = 1;
    return c;
  }
  static std::string pmBag(std::size_t i) { return pm_.dir + "/" + pm_.files.at(i); }

  static test::TempDir* tmp_;
  static BagSet pm_, pp_;
  static std::string pm_run_, pp_run_;
};

test::TempDir* PolicyRunnerTest::tmp_ = nullptr;
BagSet PolicyRunnerTest::pm_;
BagSet PolicyRunnerTest::pp_;
std::string PolicyRunnerTest::pm_run_;
std::string PolicyRunnerTest::pp_run_;

// A demo bag's frames as a RecordedDemo, as a topic gatherer would assemble them.
RecordedDemo recordingOf(const std::string& bag) {
  DatasetLoadOptions o;
  o.only_files = {fs::path(bag).filename().string()};
  const DemoDataset ds = DemoDataset::load(fs::path(bag).parent_path().string(), o);
  RecordedDemo d;
  d.env = ds.env();
  d.width = ds.imageWidth();
  d.height = ds.imageHeight();
  d.num_frames = ds.episode(0).num_frames;
  d.expected_frames = d.num_frames;
  d.frames.assign(ds.frame(0, 0), ds.frame(0, 0) + ds.frameBytes() * d.num_frames);
  d.source = "memory";
  return d;
}

void expectEmbeddingKept(const PolicyRunner& r, const std::vector<float>& z) {
  EXPECT_TRUE(r.conditioned());
  EXPECT_EQ(r.embedding(), z) << "the previous conditioning must be kept";
}

}  // namespace

TEST_F(PolicyRunnerTest, ActsOnlyWhenConditionedAndClipsActions) {
  PolicyRunner r(config(pm_run_, "pointmass"));
  EXPECT_EQ(r.env(), "pointmass");
  EXPECT_EQ(r.modelImageSize(), 8);
  EXPECT_EQ(r.frameStack(), 2);
  EXPECT_FALSE(r.discrete());
  EXPECT_EQ(r.numThreads(), 1);
  EXPECT_EQ(fs::path(r.checkpointDir()).filename(), "ckpt_000015");
  EXPECT_EQ(r.checkpoint().step, 15);

  std::vector<std::uint8_t> img(16 * 16 * 3, 90);
  const PolicyAction before = r.act(img.data(), 16, 16);
  EXPECT_FALSE(before);
  EXPECT_NE(before.error.find("not conditioned"), std::string::npos) << before.error;

  const DemoSummary s = r.setDemoFromBag(pmBag(4));
  EXPECT_EQ(s.task_id, 1);
  EXPECT_EQ(s.num_frames, 7);
  EXPECT_EQ(s.width, 16);
  EXPECT_EQ(r.embedding().size(), static_cast<std::size_t>(r.embeddingDim()));
  for (int t = 0; t < 5; ++t) {
    const PolicyAction a = r.act(img.data(), 16, 16);
    ASSERT_TRUE(a) << a.error;
    EXPECT_EQ(a.frame, t);
    ASSERT_EQ(a.continuous.size(), 2u);
    for (float v : a.continuous) {
      EXPECT_GE(v, -1.0f);
      EXPECT_LE(v, 1.0f);
    }
  }
  // Observations of another size are resized as training frames are; another aspect ratio
  // is refused, not distorted.
  std::vector<std::uint8_t> other(12 * 12 * 3, 0);
  EXPECT_TRUE(r.act(other.data(), 12, 12));
  const PolicyAction bad = r.act(other.data(), 12, 8);
  EXPECT_FALSE(bad);
  EXPECT_NE(bad.error.find("12x8"), std::string::npos) << bad.error;
}

// Several demos of one task: the normalised mean of their embeddings; copies and duplicates
// count once; demos of different tasks and an empty list are refused, the previous
// conditioning kept.
TEST_F(PolicyRunnerTest, SeveralDemosOfOneTaskConditionOnTheirMeanEmbedding) {
  PolicyRunner r(config(pm_run_));
  const std::string a = pmBag(3), b = pmBag(4), other_task = pmBag(6);  // tasks 1, 1, 2
  r.setDemoFromBag(a);
  const auto z_a = r.embedding();
  r.setDemoFromBag(b);
  const auto z_b = r.embedding();
  ASSERT_NE(z_a, z_b);

  const DemoSummary s = r.setDemosFromBags({a, b});
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_EQ(s.parts[0].source, a);
  EXPECT_EQ(s.parts[1].source, b);
  EXPECT_NE(s.source.find(a), std::string::npos) << s.source;
  EXPECT_NE(s.source.find(b), std::string::npos) << s.source;
  EXPECT_EQ(s.task_id, 1);
  EXPECT_EQ(s.num_frames, 14);
  double norm = 0;
  for (std::size_t k = 0; k < z_a.size(); ++k) norm += std::pow(z_a[k] + z_b[k], 2);
  norm = std::sqrt(norm);
  const auto z_ab = r.embedding();
  for (std::size_t k = 0; k < z_a.size(); ++k) EXPECT_NEAR(z_ab[k], (z_a[k] + z_b[k]) / norm, 1e-6);
  EXPECT_EQ(r.demoRecordings().size(), 2u);

  // k copies of one demo condition exactly as the demo alone; a list with duplicates as its
  // unique demos.
  const DemoSummary copies = r.setDemosFromBags({a, a, a});
  EXPECT_EQ(r.embedding(), z_a);
  EXPECT_TRUE(copies.parts.empty());
  EXPECT_EQ(copies.source, a);
  r.setDemosFromBags({a, b, a, b});
  EXPECT_EQ(r.embedding(), z_ab);

  // Refused, previous conditioning kept.
  try {
    r.setDemosFromBags({a, other_task});
    ADD_FAILURE() << "demos of two tasks accepted";
  } catch (const DemoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(a), std::string::npos) << m;
    EXPECT_NE(m.find(other_task), std::string::npos) << m;
    EXPECT_NE(m.find("different tasks"), std::string::npos) << m;
  }
  EXPECT_EQ(r.embedding(), z_ab);
  EXPECT_THROW(r.setDemosFromBags({}), DemoError);
  EXPECT_THROW(r.setDemos(std::vector<RecordedDemo>{}), DemoError);
  EXPECT_THROW(r.setDemosFromBags({a, pm_.dir + "/missing.bag"}), DemoError);
  EXPECT_EQ(r.embedding(), z_ab);
}

// The embedding and every action equal what the trainer's own path (FrameStore resize,
// TensorBuilder tokens and stacked states, the loaded model) computes for the same demo.
TEST_F(PolicyRunnerTest, MatchesTheTrainerPathExactly) {
  PolicyRunner r(config(pm_run_));
  const std::size_t demo_ep = 2, play_ep = 7;
  r.setDemoFromBag(pmBag(demo_ep));

  const DemoDataset ds = DemoDataset::load(pm_.dir);
  const Embedder embedder(pm_run_, 1);
  const auto z_ref = embedder.embed(ds, {demo_ep});
  EXPECT_EQ(r.embedding(), z_ref);

  const CheckpointMeta meta = readCheckpointMeta(resolveCheckpoint(pm_run_));
  OneShotModel model(meta.config.model, meta.io);
  loadModelState(resolveCheckpoint(pm_run_), model);
  model->eval();
  torch::NoGradGuard no_grad;
  const FrameStore store(ds, meta.io.image_size);
  const TensorBuilder builder(store, meta.config.model);
  const auto z = torch::tensor(z_ref).reshape({1, -1});
  r.resetEpisode();
  for (int t = 0; t < ds.episode(play_ep).num_frames; ++t) {
    const PolicyAction a = r.act(ds.frame(play_ep, t), 16, 16);
    ASSERT_TRUE(a) << a.error;
    const auto ref = model->act(builder.states({play_ep}, {t}), z).contiguous();
    ASSERT_EQ(ref.numel(), 2);
    EXPECT_FLOAT_EQ(a.continuous[0], ref.data_ptr<float>()[0]) << "t=" << t;
    EXPECT_FLOAT_EQ(a.continuous[1], ref.data_ptr<float>()[1]) << "t=" << t;
  }
}

TEST_F(PolicyRunnerTest, EitherPrecisionRunsACheckpointOfEither) {
  PolicyRunnerConfig bf16 = config(pm_run_);
  bf16.precision = "bf16";
  if (!cpuHasBf16()) {
    EXPECT_THROW(PolicyRunner r(bf16), ConfigError);
    return;
  }
  // A bf16-trained checkpoint of the same bags beside the fixture's fp32 one.
  ExperimentConfig c = tinyEnvConfig("pointmass", pm_, tmp_->file("run_pm_bf16"));
  c.precision = "bf16";
  {
    Trainer t(c);
    t.run({});
  }
  const DemoDataset ds = DemoDataset::load(pm_.dir);
  for (const std::string& run : {pm_run_, c.run_dir}) {
    PolicyRunnerConfig f = config(run), b = config(run);
    b.precision = "bf16";
    PolicyRunner r32(f), r16(b);
    r32.setDemoFromBag(pmBag(2));
    r16.setDemoFromBag(pmBag(2));
    for (std::size_t i = 0; i < r32.embedding().size(); ++i)
      EXPECT_NEAR(r16.embedding()[i], r32.embedding()[i], 0.05) << run << " z[" << i << "]";
    for (int t = 0; t < ds.episode(7).num_frames; ++t) {
      const PolicyAction a32 = r32.act(ds.frame(7, t), 16, 16);
      const PolicyAction a16 = r16.act(ds.frame(7, t), 16, 16);
      ASSERT_TRUE(a32 && a16) << a32.error << a16.error;
      EXPECT_NEAR(a16.continuous[0], a32.continuous[0], 0.05) << run << " t=" << t;
      EXPECT_NEAR(a16.continuous[1], a32.continuous[1], 0.05) << run << " t=" << t;
    }
  }
  PolicyRunnerConfig bad = config(pm_run_);
  bad.precision = "fp16";
  EXPECT_THROW(PolicyRunner r(bad), ConfigError);
}

TEST_F(PolicyRunnerTest, BagAndMemoryDemosGiveTheSameEmbedding) {
  PolicyRunner a(config(pm_run_));
  PolicyRunner b(config(pm_run_));
  a.setDemoFromBag(pmBag(5));
  const DemoSummary s = b.setDemo(recordingOf(pmBag(5)));
  EXPECT_EQ(s.source, "memory");
  EXPECT_EQ(a.embedding(), b.embedding());
  // And from a loaded dataset.
  const DemoDataset ds = DemoDataset::load(pm_.dir);
  PolicyRunner c(config(pm_run_));
  c.setDemo(ds, 5);
  EXPECT_EQ(a.embedding(), c.embedding());
  // Another demo gives another z.
  c.setDemoFromBag(pmBag(0));
  EXPECT_NE(a.embedding(), c.embedding());
}

TEST_F(PolicyRunnerTest, ResetEpisodeRestartsTheFrameStack) {
  PolicyRunner r(config(pm_run_));
  r.setDemoFromBag(pmBag(1));
  std::vector<std::uint8_t> f0(16 * 16 * 3), f1(16 * 16 * 3);
  for (std::size_t i = 0; i < f0.size(); ++i) {
    f0[i] = static_cast<std::uint8_t>(i * 7);
    f1[i] = static_cast<std::uint8_t>(255 - i * 3);
  }
  r.act(f0.data(), 16, 16);
  const PolicyAction second = r.act(f1.data(), 16, 16);  // stack [f0, f1]
  r.resetEpisode();
  const PolicyAction first = r.act(f1.data(), 16, 16);  // stack [f1, f1]
  EXPECT_EQ(first.frame, 0);
  PolicyRunner fresh(config(pm_run_));
  fresh.setDemoFromBag(pmBag(1));
  const PolicyAction ref = fresh.act(f1.data(), 16, 16);
  EXPECT_EQ(first.continuous, ref.continuous);
  EXPECT_NE(first.continuous, second.continuous);
}

TEST_F(PolicyRunnerTest, DiscreteActionsAreTheArgmax) {
  PolicyRunner r(config(pp_run_, "pinpad"));
  EXPECT_TRUE(r.discrete());
  r.setDemoFromBag(pp_.dir + "/" + pp_.files[0]);
  const DemoDataset ds = DemoDataset::load(pp_.dir);
  const CheckpointMeta meta = readCheckpointMeta(resolveCheckpoint(pp_run_));
  OneShotModel model(meta.config.model, meta.io);
  loadModelState(resolveCheckpoint(pp_run_), model);
  model->eval();
  torch::NoGradGuard no_grad;
  const FrameStore store(ds, meta.io.image_size);
  const TensorBuilder builder(store, meta.config.model);
  const auto z = torch::tensor(r.embedding()).reshape({1, -1});
  for (int t = 0; t < ds.episode(3).num_frames; ++t) {
    const PolicyAction a = r.act(ds.frame(3, t), 16, 16);
    ASSERT_TRUE(a) << a.error;
    EXPECT_TRUE(a.discrete);
    EXPECT_GE(a.index, 0);
    EXPECT_LT(a.index, 5);
    EXPECT_EQ(a.index, model->act(builder.states({3}, {t}), z).argmax(1).item<int64_t>());
  }
}

TEST_F(PolicyRunnerTest, RefusesBadDemosAndKeepsTheConditioning) {
  PolicyRunner r(config(pm_run_));
  r.setDemoFromBag(pmBag(3));
  const std::vector<float> z = r.embedding();
  auto expectRefused = [&](const std::function<void()>& f, const std::string& needle) {
    try {
      f();
      ADD_FAILURE() << "not refused (expected '" << needle << "')";
    } catch (const DemoError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    expectEmbeddingKept(r, z);
  };
  // Another environment.
  expectRefused([&] { r.setDemoFromBag(pp_.dir + "/" + pp_.files[0]); }, "pinpad");
  // Frames of another aspect ratio than the model's (square) frames.
  FixtureEpisode wide;
  wide.width = 24;
  wide.height = 16;
  writeDemoBag(tmp_->file("wide.bag"), wide);
  expectRefused([&] { r.setDemoFromBag(tmp_->file("wide.bag")); }, "24x16");
  // Missing, truncated, empty.
  expectRefused([&] { r.setDemoFromBag(tmp_->file("nope.bag")); }, "does not exist");
  fs::copy_file(pmBag(0), tmp_->file("cut.bag"), fs::copy_options::overwrite_existing);
  test::truncateFile(tmp_->file("cut.bag"), 0.6);
  expectRefused([&] { r.setDemoFromBag(tmp_->file("cut.bag")); }, "cut.bag");
  FixtureEpisode empty;
  empty.width = empty.height = 16;
  empty.steps = 0;
  writeDemoBag(tmp_->file("empty.bag"), empty);
  expectRefused([&] { r.setDemoFromBag(tmp_->file("empty.bag")); }, "empty");
  // In memory: lost frames, broken buffers, one frame.
  RecordedDemo d = recordingOf(pmBag(0));
  RecordedDemo cut = d;
  cut.num_frames -= 2;
  cut.frames.resize(cut.frames.size() - 2 * 16 * 16 * 3);
  expectRefused([&] { r.setDemo(cut); }, "truncated: 5 of 7 frames");
  RecordedDemo bytes = d;
  bytes.frames.pop_back();
  expectRefused([&] { r.setDemo(bytes); }, "frame bytes");
  RecordedDemo one = d;
  one.num_frames = 1;
  one.expected_frames = -1;
  one.frames.resize(16 * 16 * 3);
  expectRefused([&] { r.setDemo(one); }, "single frame");
  RecordedDemo none = d;
  none.num_frames = 0;
  none.frames.clear();
  expectRefused([&] { r.setDemo(none); }, "empty");
  RecordedDemo other_env = d;
  other_env.env = "pinpad";
  expectRefused([&] { r.setDemo(other_env); }, "'pinpad' demo");
  // Still acting on the kept demo.
  std::vector<std::uint8_t> img(16 * 16 * 3, 10);
  EXPECT_TRUE(r.act(img.data(), 16, 16));
}

TEST_F(PolicyRunnerTest, AFixedObservationSizeTakesDemosOfAnySquareSize) {
  PolicyRunnerConfig c = config(pm_run_);
  c.image_width = c.image_height = 64;
  PolicyRunner r(c);
  // A 16x16 demo (resized to the model's size like a 64x64 one would be).
  r.setDemoFromBag(pmBag(0));
  EXPECT_TRUE(r.conditioned());
  std::vector<std::uint8_t> obs(64 * 64 * 3, 10);
  EXPECT_TRUE(r.act(obs.data(), 64, 64));
  const PolicyAction bad = r.act(obs.data(), 16, 16);
  EXPECT_FALSE(bad);
  EXPECT_NE(bad.error.find("this policy takes 64x64"), std::string::npos) << bad.error;
  c.image_width = 0;
  EXPECT_THROW(PolicyRunner bad(c), ConfigError);
  c = config("");
  EXPECT_THROW(PolicyRunner bad(c), ConfigError);
}

TEST_F(PolicyRunnerTest, RefusesBadCheckpoints) {
  auto expectRefused = [&](const PolicyRunnerConfig& c, const std::string& needle) {
    try {
      PolicyRunner r(c);
      ADD_FAILURE() << "checkpoint " << c.checkpoint << " not refused";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectRefused(config(tmp_->file("no_such_run")), "does not exist");
  expectRefused(config(pm_run_, "pinpad"), "trained for env 'pointmass'");
  expectRefused(config(pm_.dir), "no complete checkpoint");

  // A checkpoint without model.pt.
  const fs::path src = resolveCheckpoint(pm_run_);
  const fs::path run2 = tmp_->file("run_copy");
  fs::create_directories(run2);
  fs::copy(src, run2 / "ckpt_000015", fs::copy_options::recursive);
  fs::remove(run2 / "ckpt_000015" / "model.pt");
  expectRefused(config((run2 / "ckpt_000015").string()), "no model.pt");

  // model.pt of another architecture (the pinpad model's weights).
  fs::copy_file(fs::path(resolveCheckpoint(pp_run_)) / "model.pt",
                run2 / "ckpt_000015" / "model.pt");
  expectRefused(config((run2 / "ckpt_000015").string()), "model.pt");

  // A run config.yaml whose architecture differs from the checkpoint's.
  const fs::path run3 = tmp_->file("run_arch");
  fs::create_directories(run3);
  fs::copy(src, run3 / "ckpt_000015", fs::copy_options::recursive);
  ExperimentConfig other = readCheckpointMeta(src.string()).config;
  other.model.hidden *= 2;
  saveExperimentConfig(other, (run3 / "config.yaml").string());
  expectRefused(config((run3 / "ckpt_000015").string()), "model.hidden");
  // The same checkpoint with a matching config.yaml loads.
  saveExperimentConfig(readCheckpointMeta(src.string()).config, (run3 / "config.yaml").string());
  EXPECT_NO_THROW(PolicyRunner ok(config((run3 / "ckpt_000015").string())));
}

TEST_F(PolicyRunnerTest, OracleIsConditionedOnTheDemosTrueTask) {
  // The oracle baseline trains on labelled demos through their task ids and is evaluated
  // through the same runner calls as the one-shot policy (setDemo, act).
  ExperimentConfig c = tinyEnvConfig("pointmass", pm_, tmp_->file("run_oracle"));
  c.loss.contrastive_weight = 0;
  c.model.conditioning = "task";
  std::vector<double> imitation;
  {
    Trainer t(c);
    t.run([&](const StepMetrics& m) {
      imitation.push_back(m.loss("imitation"));
      return true;
    });
  }
  ASSERT_FALSE(imitation.empty());
  EXPECT_TRUE(std::isfinite(imitation.back()));

  PolicyRunner oracle(config(tmp_->file("run_oracle")));
  EXPECT_TRUE(oracle.isOracle());
  PolicyRunner one_shot(config(pm_run_));
  EXPECT_FALSE(one_shot.isOracle());

  // pm_.files: 3 demos of task 0, then task 1, then task 2.
  const std::vector<float> z0 = [&] {
    oracle.setDemoFromBag(pmBag(0));
    return oracle.embedding();
  }();
  oracle.setDemoFromBag(pmBag(1));
  EXPECT_EQ(oracle.embedding(), z0) << "same task, same z, whatever the demo's frames";
  const DemoDataset ds = DemoDataset::load(pm_.dir);
  oracle.setDemo(ds, static_cast<std::size_t>(ds.findEpisode(pm_.files.at(2))));
  EXPECT_EQ(oracle.embedding(), z0) << "the evaluator's path reads the task from the bag";
  oracle.setDemoFromBag(pmBag(3));
  EXPECT_NE(oracle.embedding(), z0) << "another task, another z";
  double norm = 0;
  for (float v : oracle.embedding()) norm += v * v;
  EXPECT_NEAR(norm, 1.0, 1e-5);

  oracle.resetEpisode();
  const RecordedDemo rec = recordingOf(pmBag(0));
  std::vector<std::uint8_t> obs(rec.frames.begin(), rec.frames.begin() + 16 * 16 * 3);
  const PolicyAction a = oracle.act(obs.data(), 16, 16);
  ASSERT_TRUE(a) << a.error;
  ASSERT_EQ(a.continuous.size(), 2u);

  // A demo whose task is unknown (an in-memory recording without episode info) is refused.
  const std::vector<float> kept = oracle.embedding();
  EXPECT_THROW(oracle.setDemo(rec), DemoError);
  expectEmbeddingKept(oracle, kept);
}

TEST_F(PolicyRunnerTest, OracleConfigIsRefusedWithDemoLosses) {
  ExperimentConfig c = tinyEnvConfig("pointmass", pm_, tmp_->file("run_bad_oracle"));
  c.model.conditioning = "task";
  c.loss.contrastive_weight = 1.0;
  EXPECT_THROW(c.validate(), ConfigError);
  c.loss.contrastive_weight = 0;
  c.loss.self_supervised_weight = 0.05;
  EXPECT_THROW(c.validate(), ConfigError);
  c.loss.self_supervised_weight = 0;
  c.model.conditioning = "label";
  EXPECT_THROW(c.validate(), ConfigError);
  c.model.conditioning = "task";
  EXPECT_NO_THROW(c.validate());
  Trainer t(c);
  EXPECT_THROW(t.setPseudoPairs({{0, 1}}), ConfigError);
}
