#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <ssosil_testing/small_disk.h>

#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/one_shot_model.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "synthetic_data.h"

using namespace ssosil_learning;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("ssosil_test_ckpt_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

// The suite's tiny model (16 px frames) and the meta of its checkpoint at `step`.
struct TinyRun {
  ExperimentConfig cfg = testing_data::tinyConfig();
  ModelIo io = [] {
    ModelIo io;
    io.image_size = 16;
    return io;
  }();
  OneShotModel model{cfg.model, io};
  CheckpointMeta meta(std::int64_t step) const {
    CheckpointMeta m;
    m.config = cfg;
    m.io = io;
    m.step = step;
    return m;
  }
};

}  // namespace

TEST(Checkpoint, RoundTripGivesIdenticalOutputs) {
  const fs::path run = freshDir("roundtrip");
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.model.conv_film = true;
  ModelIo io;
  io.image_size = 16;
  torch::manual_seed(1);
  OneShotModel a(cfg.model, io);
  torch::optim::Adam opt(a->parameters(), torch::optim::AdamOptions(1e-3));
  CheckpointMeta meta;
  meta.step = 500;
  meta.config = cfg;
  meta.io = io;
  meta.dataset_fingerprint = "abc";
  meta.git_commit = "deadbeef";
  meta.compute_seconds = 12.5;
  const std::string dir = writeCheckpoint(run.string(), meta, a, &opt);
  EXPECT_EQ(fs::path(dir).filename(), "ckpt_000500");
  EXPECT_TRUE(fs::exists(run / "ckpt_000500" / "model.pt"));
  EXPECT_TRUE(fs::exists(run / "ckpt_000500" / "optim.pt"));
  EXPECT_FALSE(fs::exists(run / "ckpt_000500.tmp"));
  EXPECT_EQ(fs::canonical(run / "latest"), fs::canonical(dir));
  EXPECT_EQ(resolveCheckpoint(run.string()), latestCheckpoint(run.string()));

  const CheckpointMeta back = readCheckpointMeta(dir);
  EXPECT_EQ(back.step, 500);
  EXPECT_EQ(back.git_commit, "deadbeef");
  EXPECT_EQ(back.dataset_fingerprint, "abc");
  EXPECT_DOUBLE_EQ(back.compute_seconds, 12.5);
  EXPECT_TRUE(back.config.model == cfg.model);
  EXPECT_DOUBLE_EQ(back.config.optim.lr, cfg.optim.lr);

  torch::manual_seed(2);  // different initial weights
  OneShotModel b(back.config.model, back.io);
  loadModelState(dir, b);
  a->eval();
  b->eval();
  DemoInput demos;
  demos.segments.push_back({torch::rand({3, 6, 16, 16}), {1, 1, 1}});
  const auto states = torch::rand({3, 6, 16, 16});
  const auto za = a->embed(demos), zb = b->embed(demos);
  EXPECT_TRUE(torch::equal(za, zb));
  EXPECT_TRUE(torch::equal(a->act(states, za), b->act(states, zb)));
  fs::remove_all(run);
}

TEST(Checkpoint, LatestIgnoresPartialWrites) {
  const fs::path run = freshDir("partial");
  TinyRun tiny;
  CheckpointMeta meta = tiny.meta(100);
  OneShotModel& model = tiny.model;
  writeCheckpoint(run.string(), meta, model, nullptr);
  // A kill during the next write leaves a .tmp directory and an untouched `latest`.
  fs::create_directories(run / "ckpt_000200.tmp");
  std::ofstream(run / "ckpt_000200.tmp" / "model.pt") << "partial";
  EXPECT_EQ(fs::path(latestCheckpoint(run.string())).filename(), "ckpt_000100");
  // A dangling `latest` falls back to the newest complete checkpoint.
  meta.step = 150;
  writeCheckpoint(run.string(), meta, model, nullptr);
  fs::remove_all(run / "ckpt_000150");
  EXPECT_EQ(fs::path(latestCheckpoint(run.string())).filename(), "ckpt_000100");
  EXPECT_THROW(resolveCheckpoint((run / "nothing").string()), CheckpointError);
  fs::remove_all(run);
}

// What a path lacks to be a checkpoint is named: callers (the policy, the relabeler, the
// report) pass any user path straight to resolveCheckpoint.
TEST(Checkpoint, ResolveNamesWhatAPathLacks) {
  const fs::path run = freshDir("lacks");
  auto refusal = [](const fs::path& p) {
    try {
      resolveCheckpoint(p.string());
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal(run / "nothing").find("does not exist"), std::string::npos);
  fs::create_directories(run / "meta_only");
  std::ofstream(run / "meta_only" / CHECKPOINT_META_FILE) << "step: 1\n";
  EXPECT_NE(refusal(run / "meta_only").find("has no model.pt"), std::string::npos);
  fs::create_directories(run / "model_only");
  std::ofstream(run / "model_only" / CHECKPOINT_MODEL_FILE) << "weights";
  EXPECT_NE(refusal(run / "model_only").find("has no meta.yaml"), std::string::npos);
  fs::create_directories(run / "empty");
  EXPECT_NE(refusal(run / "empty").find("no complete checkpoint"), std::string::npos);
  EXPECT_FALSE(hasCheckpoint((run / "empty").string()));

  TinyRun tiny;
  CheckpointMeta meta = tiny.meta(7);
  meta.compute_seconds = 1.5;
  const std::string written = writeCheckpoint((run / "run").string(), meta, tiny.model, nullptr);
  EXPECT_TRUE(isCheckpointDir(written));
  EXPECT_FALSE(isCheckpointDir((run / "run").string()));
  EXPECT_TRUE(hasCheckpoint((run / "run").string()));
  EXPECT_TRUE(hasCheckpoint(written));
  EXPECT_EQ(resolveCheckpoint((run / "run").string()), written);
  EXPECT_EQ(readCheckpointMeta(written).compute_seconds, 1.5);
  fs::remove_all(run);
}

// The disk fills up during a checkpoint: a CheckpointError that says so, the previous
// checkpoint untouched and still `latest`, and nothing of the failed one left behind.
TEST(Checkpoint, FullDiskKeepsThePreviousCheckpoint) {
  ssosil_testing::SmallDisk disk(4 * 1024 * 1024);
  if (!disk.mounted()) GTEST_SKIP() << disk.why();
  const fs::path run = fs::path(disk.path()) / "run";
  ExperimentConfig cfg = testing_data::tinyConfig();
  ModelIo io;
  io.image_size = 16;
  OneShotModel model(cfg.model, io);
  torch::optim::Adam opt(model->parameters(), torch::optim::AdamOptions(1e-3));
  CheckpointMeta meta;
  meta.config = cfg;
  meta.io = io;
  meta.step = 100;
  const std::string first = writeCheckpoint(run.string(), meta, model, &opt);
  std::uintmax_t first_bytes = 0;
  for (const auto& f : fs::recursive_directory_iterator(first)) first_bytes += f.file_size();
  ASSERT_LT(2 * first_bytes, 4u * 1024 * 1024) << "precondition: two checkpoints fit the disk";

  // Leave room for about half a checkpoint, at each of several offsets into the write.
  for (const double fraction : {0.05, 0.5, 0.95}) {
    SCOPED_TRACE(fraction);
    const fs::path filler = fs::path(disk.path()) / "filler";
    {
      std::ofstream out(filler, std::ios::binary);
      const std::string block(4096, 'x');
      const auto keep = static_cast<std::uintmax_t>(fraction * static_cast<double>(first_bytes));
      while (fs::space(disk.path()).available > keep) out << block << std::flush;
    }
    meta.step = 200;
    try {
      writeCheckpoint(run.string(), meta, model, &opt);
      ADD_FAILURE() << "a checkpoint was written into " << fs::space(disk.path()).available
                    << " free bytes";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos)
          << e.what();
    }
    std::vector<std::string> names;
    for (const auto& f : fs::directory_iterator(run)) names.push_back(f.path().filename());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"ckpt_000100", "latest"}));
    EXPECT_EQ(latestCheckpoint(run.string()), first);
    OneShotModel back(cfg.model, io);
    EXPECT_NO_THROW(loadModelState(first, back));
    EXPECT_EQ(readCheckpointMeta(first).step, 100);
    fs::remove(filler);
  }
}

TEST(Checkpoint, ResumeGivesTheSameNextStep) {
  const fs::path run = freshDir("resume");
  const auto data = testing_data::makeSynthetic({});
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.run_dir = run.string();
  cfg.steps = 20;
  cfg.loss.self_supervised_weight = 0.05;  // exercises the augmentation stream too

  StepMetrics expected;
  std::vector<float> z_before;
  {
    Trainer trainer(cfg, data.dataset, data.labels);
    for (int i = 0; i < 4; ++i) trainer.step();
    trainer.saveCheckpoint();
    z_before = trainer.embed({0, 1, 2});
    expected = trainer.step();  // what the run would have done next
  }
  // "Kill" after step 5 without a checkpoint; restart from the same run dir.
  Trainer resumed(cfg, data.dataset, data.labels);
  ASSERT_EQ(resumed.currentStep(), 4);
  EXPECT_EQ(resumed.embed({0, 1, 2}), z_before);
  const StepMetrics next = resumed.step();
  EXPECT_EQ(next.step, 5);
  EXPECT_DOUBLE_EQ(next.lr, expected.lr);
  EXPECT_NEAR(next.total_loss, expected.total_loss, 1e-5);
  for (const auto& [name, value] : expected.losses)
    EXPECT_NEAR(next.loss(name), value, 1e-5) << name;
  EXPECT_NEAR(next.grad_norm, expected.grad_norm, 1e-4);

  // The Embedder reads the same checkpoint.
  Embedder embedder(run.string());
  EXPECT_EQ(embedder.step(), 4);
  const auto z = embedder.embed(*data.dataset, {0, 1, 2});
  ASSERT_EQ(z.size(), z_before.size());
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_NEAR(z[i], z_before[i], 1e-6);

  // A run dir whose checkpoint has another model refuses to resume.
  ExperimentConfig other = cfg;
  other.model.hidden = 48;
  EXPECT_THROW(Trainer(other, data.dataset, data.labels), CheckpointError);
  fs::remove_all(run);
}

TEST(Checkpoint, InitCheckpointGivesTheWeightsNotTheStep) {
  const fs::path teacher = freshDir("init_teacher"), student = freshDir("init_student");
  const auto data = testing_data::makeSynthetic({});
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.run_dir = teacher.string();
  cfg.steps = 20;
  std::vector<float> z_teacher;
  {
    Trainer trainer(cfg, data.dataset, data.labels);
    for (int i = 0; i < 6; ++i) trainer.step();
    trainer.saveCheckpoint();
    z_teacher = trainer.embed({0, 1, 2});
  }
  ExperimentConfig scfg = cfg;
  scfg.run_dir = student.string();
  scfg.seed = cfg.seed + 1;  // its own batch order
  scfg.init_checkpoint = teacher.string();
  std::vector<float> z_after;
  {
    Trainer warm(scfg, data.dataset, data.labels);
    EXPECT_EQ(warm.currentStep(), 0);
    EXPECT_EQ(warm.embed({0, 1, 2}), z_teacher);
    EXPECT_EQ(warm.step().step, 1);
    warm.saveCheckpoint();
    z_after = warm.embed({0, 1, 2});
  }
  // Without it the same seed starts elsewhere.
  ExperimentConfig cold = scfg;
  cold.init_checkpoint.clear();
  cold.run_dir.clear();
  EXPECT_NE(Trainer(cold, data.dataset, data.labels).embed({0, 1, 2}), z_teacher);
  // A run dir with its own checkpoint resumes from it, not from init_checkpoint.
  Trainer again(scfg, data.dataset, data.labels);
  EXPECT_EQ(again.currentStep(), 1);
  EXPECT_EQ(again.embed({0, 1, 2}), z_after);
  // Another model, or no checkpoint at all, is refused.
  ExperimentConfig other = scfg;
  other.run_dir.clear();
  other.model.hidden = 48;
  EXPECT_THROW(Trainer(other, data.dataset, data.labels), CheckpointError);
  other = scfg;
  other.run_dir.clear();
  other.init_checkpoint = (student / "missing").string();
  EXPECT_THROW(Trainer(other, data.dataset, data.labels), CheckpointError);
  fs::remove_all(teacher);
  fs::remove_all(student);
}
