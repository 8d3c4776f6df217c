#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>

#include "bag_fixtures.h"
#include "ssosil_learning/model/checkpoint.h"
#include "ssosil_learning/model/precision.h"
#include "ssosil_learning/relabel/embedder.h"
#include "ssosil_learning/train/trainer.h"
#include "ssosil_learning/util/errors.h"
#include "ssosil_learning/util/run_files.h"
#include "synthetic_data.h"

using namespace ssosil_learning;
using testing_data::makeSynthetic;
using testing_data::SyntheticSpec;
namespace fs = std::filesystem;

namespace {

double mean(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  return std::accumulate(v.begin() + begin, v.begin() + end, 0.0) / (end - begin);
}

// Runs the trainer to its end: the imitation loss of every step (none may be skipped).
std::vector<double> imitationLosses(Trainer& trainer) {
  std::vector<double> imitation;
  trainer.run([&](const StepMetrics& m) {
    EXPECT_FALSE(m.skipped);
    imitation.push_back(m.loss("imitation"));
    return true;
  });
  return imitation;
}

}  // namespace

TEST(Retrieval, ScoresByHand) {
  // 1-D points: tasks 0 at 0.0, 0.1; task 1 at 1.0, 1.2, 5.0.
  const std::vector<float> e = {0.0f, 0.1f, 1.0f, 1.2f, 5.0f};
  const std::vector<int> t = {0, 0, 1, 1, 1};
  // TR@1: 0->1 ok, 1->0 ok, 2->3 ok, 3->2 ok, 4->3 ok.
  EXPECT_DOUBLE_EQ(retrievalScore(e, 1, t, 1), 1.0);
  // TR@2: 0:{1,2} 1/2; 1:{0,2} 1/2; 2:{3,1} 1/2; 3:{2,1} 1/2; 4:{3,2} 1.
  EXPECT_DOUBLE_EQ(retrievalScore(e, 1, t, 2), (0.5 * 4 + 1.0) / 5);
  // Unknown tasks (-1) are neither queries nor neighbours: without 1.0, 1.2's nearest is
  // 0.1 (task 0), so TR@1 = 3/4.
  EXPECT_DOUBLE_EQ(retrievalScore(e, 1, {0, 0, -1, 1, 1}, 1), 0.75);
}

TEST(Trainer, OverfitsTinySyntheticDataset) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto data = makeSynthetic({});  // 4 tasks x 6 demos, continuous actions
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.steps = 150;
  Trainer trainer(cfg, data.dataset, data.labels);

  const auto before = trainer.embed();
  const double tr_before = retrievalScore(before, trainer.embeddingDim(), data.tasks, 1);

  const std::vector<double> imitation = imitationLosses(trainer);
  ASSERT_EQ(imitation.size(), 150u);
  const double start = mean(imitation, 0, 10);
  const double end = mean(imitation, 140, 150);
  EXPECT_LT(end, 0.2 * start) << "imitation " << start << " -> " << end;

  const auto after = trainer.embed();
  const double tr_after = retrievalScore(after, trainer.embeddingDim(), data.tasks, 1);
  const double tr5 = retrievalScore(after, trainer.embeddingDim(), data.tasks, 5);
  EXPECT_DOUBLE_EQ(tr_after, 1.0) << "TR@1 before training " << tr_before;
  EXPECT_DOUBLE_EQ(tr5, 1.0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "imitation " << start << " -> " << end << ", TR@1 " << tr_before << " -> "
            << tr_after << ", " << seconds << " s\n";
}

TEST(Trainer, Bf16TrainingLearnsAndRecordsThePrecisionThatRan) {
  const auto data = makeSynthetic({});
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.precision = "bf16";
  if (!cpuHasBf16()) {  // refused before any work, naming the flags
    try {
      Trainer trainer(cfg, data.dataset, data.labels);
      FAIL() << "bf16 on a CPU without the instructions must be refused";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("avx512_bf16"), std::string::npos) << e.what();
    }
    cfg.precision = "auto";
  }
  char tmpl[] = "/tmp/ssosil_bf16_XXXXXX";
  ASSERT_NE(::mkdtemp(tmpl), nullptr);
  cfg.run_dir = std::string(tmpl) + "/run";
  cfg.steps = 150;
  cfg.checkpoint_every = 0;
  Trainer trainer(cfg, data.dataset, data.labels);
  const std::string ran = cpuHasBf16() ? "bf16" : "fp32";
  EXPECT_EQ(trainer.config().precision, ran);
  const std::vector<double> imitation = imitationLosses(trainer);
  ASSERT_EQ(imitation.size(), 150u);
  EXPECT_LT(mean(imitation, 140, 150), 0.2 * mean(imitation, 0, 10));
  EXPECT_NE(test::readBinary(fs::path(cfg.run_dir) / "config.yaml").find("precision: " + ran),
            std::string::npos);
  EXPECT_EQ(readCheckpointMeta(resolveCheckpoint(cfg.run_dir)).config.precision, ran);
  fs::remove_all(tmpl);
}

TEST(Trainer, DiscreteCompositionalWithSelfSupervisionAndFiles) {
  SyntheticSpec spec;
  spec.discrete = true;
  spec.status_bar = true;
  spec.labelled_fraction = 0.5;  // half the demos unlabelled: the SSL loss uses them
  const auto data = makeSynthetic(spec);
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.model.demo_encoder = "compositional";
  cfg.model.frame_stack = 1;
  cfg.loss.self_supervised_weight = 0.05;
  cfg.steps = 120;
  cfg.checkpoint_every = 30;
  cfg.plot_script = "";  // finds scripts/plot_losses.py (tests run in the package dir)
  const fs::path run =
      fs::temp_directory_path() / ("ssosil_test_trainer_" + std::to_string(::getpid()));
  fs::remove_all(run);
  cfg.run_dir = run.string();

  std::vector<std::string> log;
  TrainerHooks hooks;
  hooks.log = [&](const std::string& m) { log.push_back(m); };
  hooks.git_commit = "0123456789abcdef";
  std::vector<double> imitation;
  {
    Trainer trainer(cfg, data.dataset, data.labels, hooks);
    EXPECT_EQ(trainer.labelledEpisodes().size(), 12u);
    EXPECT_EQ(trainer.unlabelledEpisodes().size(), 12u);
    // Stop after 50 steps: a checkpoint is written at the stop.
    trainer.run([&](const StepMetrics& m) {
      EXPECT_TRUE(std::isfinite(m.loss("self_supervised")));
      EXPECT_TRUE(std::isfinite(m.loss("contrastive")));
      imitation.push_back(m.loss("imitation"));
      if (m.step == 30) {
        EXPECT_FALSE(m.checkpoint.empty());
      }
      return m.step < 50;
    });
    EXPECT_EQ(trainer.currentStep(), 50);
  }
  EXPECT_TRUE(fs::exists(run / "config.yaml"));
  EXPECT_TRUE(fs::exists(run / "ckpt_000030" / "meta.yaml"));
  EXPECT_EQ(fs::canonical(run / "latest").filename(), "ckpt_000050");

  // The same run dir resumes at 50 and finishes.
  {
    Trainer trainer(cfg, data.dataset, data.labels, hooks);
    EXPECT_EQ(trainer.currentStep(), 50);
    trainer.run([&](const StepMetrics& m) {
      imitation.push_back(m.loss("imitation"));
      return true;
    });
    EXPECT_EQ(trainer.currentStep(), 120);
  }
  ASSERT_EQ(imitation.size(), 120u);
  EXPECT_LT(mean(imitation, 110, 120), 0.5 * mean(imitation, 0, 10))
      << mean(imitation, 0, 10) << " -> " << mean(imitation, 110, 120);

  // metrics.csv: a header and rows every metrics_every (10) steps, none duplicated.
  std::ifstream csv(run / "metrics.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("step,phase,", 0), 0u);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 12);
  const auto meta = test::readBinary(run / "ckpt_000120" / "meta.yaml");
  EXPECT_NE(meta.find("git_commit: 0123456789abcdef"), std::string::npos);
  if (fs::exists(run / "loss_curves.png")) {
    std::cout << "loss curves written\n";
  } else {
    std::cout << "no loss plot (matplotlib missing?):";
    for (const auto& l : log) std::cout << " " << l;
    std::cout << "\n";
  }
  fs::remove_all(run);
}

TEST(Trainer, RefusesBadInput) {
  const auto data = makeSynthetic({});
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.env = "pointmass";  // the dataset is "synthetic"
  EXPECT_THROW(Trainer(cfg, data.dataset, data.labels), ConfigError);
  cfg = testing_data::tinyConfig();
  Trainer trainer(cfg, data.dataset, data.labels);
  EXPECT_NO_THROW(trainer.setPseudoPairs({{0, 0}}));  // a demo with itself: a self pair
  EXPECT_THROW(trainer.setPseudoPairs({{0, 999}}), DataError);
  EXPECT_THROW(trainer.setPseudoPairs({{999, 999}}), DataError);
  EXPECT_THROW(trainer.saveCheckpoint(), CheckpointError);  // no run_dir
}

TEST(Trainer, PseudoPairsAddAnImitationLoss) {
  SyntheticSpec spec;
  spec.labelled_fraction = 0.34;  // 2 of 6 labelled per task
  const auto data = makeSynthetic(spec);
  ExperimentConfig cfg = testing_data::tinyConfig();
  Trainer trainer(cfg, data.dataset, data.labels);
  // Perfect pseudo-pairs among the unlabelled demos (true tasks stand in for a kNN).
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (auto a : trainer.unlabelledEpisodes())
    for (auto b : trainer.unlabelledEpisodes())
      if (a != b && data.tasks[a] == data.tasks[b]) pairs.emplace_back(a, b);
  trainer.setPseudoPairs(pairs);
  const StepMetrics m = trainer.step();
  EXPECT_TRUE(std::isfinite(m.loss("pseudo_imitation")));
  EXPECT_TRUE(std::isfinite(m.loss("imitation")));
}

TEST(Trainer, AugmentedLabelledViewsAreSeededAndChangeTheLabelledLosses) {
  const auto data = makeSynthetic({});
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.loss.augment.hflip_prob = 1.0;                // every augmented view differs from its demo
  ASSERT_EQ(cfg.loss.self_supervised_weight, 0.0);  // the views come without the view loss
  auto firstStep = [&](bool augment_labelled) {
    cfg.loss.augment_labelled = augment_labelled;
    Trainer trainer(cfg, data.dataset, data.labels);
    return trainer.step();
  };
  const StepMetrics plain = firstStep(false), plain_again = firstStep(false);
  const StepMetrics views = firstStep(true), views_again = firstStep(true);
  EXPECT_EQ(plain.loss("contrastive"), plain_again.loss("contrastive"));
  EXPECT_EQ(views.loss("contrastive"), views_again.loss("contrastive"));  // seeded draws
  EXPECT_EQ(views.loss("imitation"), views_again.loss("imitation"));
  EXPECT_NE(views.loss("contrastive"), plain.loss("contrastive"));  // z of the views
  EXPECT_NE(views.loss("imitation"), plain.loss("imitation"));      // conditions imitation
}

TEST(Trainer, HueRotationIsSeededAndChangesTheLabelledLosses) {
  const auto data = makeSynthetic({});
  ExperimentConfig cfg = testing_data::tinyConfig();
  auto firstStep = [&](double share) {
    cfg.loss.hue_rotation = share;
    Trainer trainer(cfg, data.dataset, data.labels);
    return trainer.step();
  };
  const StepMetrics plain = firstStep(0.0);
  const StepMetrics turned = firstStep(1.0), turned_again = firstStep(1.0);
  EXPECT_EQ(turned.loss("contrastive"), turned_again.loss("contrastive"));  // seeded draws
  EXPECT_EQ(turned.loss("imitation"), turned_again.loss("imitation"));
  EXPECT_NE(turned.loss("contrastive"), plain.loss("contrastive"));  // z of recoloured demos
  EXPECT_NE(turned.loss("imitation"), plain.loss("imitation"));      // recoloured states
}

TEST(Trainer, PlotFailureIsLoggedNotFatal) {
  const auto data = makeSynthetic({});
  ExperimentConfig cfg = testing_data::tinyConfig();
  cfg.steps = 2;
  cfg.plot_script = "/nonexistent/plot_losses.py";
  const fs::path run =
      fs::temp_directory_path() / ("ssosil_test_plot_" + std::to_string(::getpid()));
  fs::remove_all(run);
  cfg.run_dir = run.string();
  std::vector<std::string> log;
  TrainerHooks hooks;
  hooks.log = [&](const std::string& m) { log.push_back(m); };
  Trainer trainer(cfg, data.dataset, data.labels, hooks);
  EXPECT_NO_THROW(trainer.run(nullptr));
  EXPECT_EQ(trainer.currentStep(), 2);
  bool logged = false;
  for (const auto& l : log) logged = logged || l.find("loss plot failed") != std::string::npos;
  EXPECT_TRUE(logged);
  EXPECT_TRUE(fs::exists(run / "ckpt_000002" / "model.pt"));
  fs::remove_all(run);
}

TEST(GitCommit, MarksUncommittedCodeChangesOnly) {
  const fs::path repo = fs::temp_directory_path() / ("ssosil_git_" + std::to_string(::getpid()));
  fs::remove_all(repo);
  fs::create_directories(repo / "src");
  fs::create_directories(repo / "results");
  std::ofstream(repo / "src" / "a.cpp") << "int a;\n";
  std::ofstream(repo / "results" / "r.md") << "r\n";
  const std::string git = "git -C '" + repo.string() + "' ";
  ASSERT_EQ(std::system((git + "init -q && " + git + "add -A && " + git +
                         "-c user.name=t -c user.email=t@t commit -q -m init")
                            .c_str()),
            0);
  const std::string clean = currentGitCommit(repo.string());
  ASSERT_EQ(clean.size(), 40u) << clean;
  std::ofstream(repo / "results" / "r.md") << "changed results\n";
  EXPECT_EQ(currentGitCommit(repo.string()), clean);  // results are not code
  std::ofstream(repo / "src" / "a.cpp") << "int b;\n";
  EXPECT_EQ(currentGitCommit(repo.string()), clean + "-dirty");
  EXPECT_EQ(currentGitCommit((repo / "missing").string()), "unknown");
  fs::remove_all(repo);
  // The built tree's commit, whatever the working directory (here one outside any repository).
  const std::string built = currentGitCommit(fs::path(__FILE__).parent_path().string());
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  EXPECT_EQ(currentGitCommit("."), "unknown");
  EXPECT_EQ(sourceGitCommit(), built);
  fs::current_path(cwd);
}

// A progress line for the first and the last step, a checkpoint and a skipped update; the
// steps between wait for the period.
TEST(ProgressThrottle, TheStepsWorthALine) {
  ProgressThrottle throttle(3600.0);
  StepMetrics m;
  m.total_steps = 100;
  std::vector<std::int64_t> due;
  for (m.step = 1; m.step <= m.total_steps; ++m.step) {
    m.checkpoint = m.step == 50 ? "ckpt_000050" : "";
    m.skipped = m.step == 70;
    if (throttle.due(m)) due.push_back(m.step);
  }
  EXPECT_EQ(due, (std::vector<std::int64_t>{1, 50, 70, 100}));
  ProgressThrottle every(0.0);
  m.step = 2;
  m.checkpoint.clear();
  m.skipped = false;
  EXPECT_TRUE(every.due(m));
  EXPECT_TRUE(every.due(m));
}
