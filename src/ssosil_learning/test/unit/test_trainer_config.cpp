#include <gtest/gtest.h>

#include <string>

#include "ssosil_learning/errors.h"
#include "ssosil_learning/trainer_config.h"

using namespace ssosil_learning;

namespace {

// The ConfigError's message, or "" if none was thrown.
template <class F>
std::string configError(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TrainerConfig, DefaultsAreValidAndRoundTrip) {
  TrainerConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.threads, 2);
  EXPECT_EQ(c.model.hidden, 128);
  EXPECT_EQ(c.model.film_blocks, 3);
  EXPECT_DOUBLE_EQ(c.loss.contrastive_weight, 10.0);
  EXPECT_DOUBLE_EQ(c.loss.temperature, 0.1);
  c.optim.lr = 3e-4;
  c.model.conv_channels = {16, 32, 32, 64, 64};
  c.run_dir = "runs/x y";
  const TrainerConfig back = trainerConfigFromYaml(trainerConfigToYaml(c));
  EXPECT_EQ(trainerConfigToYaml(back), trainerConfigToYaml(c));
  EXPECT_DOUBLE_EQ(back.optim.lr, 3e-4);
  EXPECT_TRUE(back.model == c.model);
  EXPECT_EQ(back.run_dir, "runs/x y");
  // Every architecture and initialisation key takes part in the model check a resume makes.
  for (const char* o :
       {"model.input_scale=4", "model.film_zero_init=true", "model.shared_frame_encoder=false"}) {
    TrainerConfig d = c;
    applyOverride(d, o);
    EXPECT_TRUE(d.model != c.model) << o;
    EXPECT_TRUE(trainerConfigFromYaml(trainerConfigToYaml(d)).model == d.model) << o;
  }
}

TEST(TrainerConfig, RemovedOptionsLoadOnlyWhenOff) {
  // Checkpoints of earlier versions recorded model.group_norm / coord_conv: false.
  EXPECT_NO_THROW(trainerConfigFromYaml("model:\n  group_norm: false\n  coord_conv: false\n"));
  EXPECT_NE(configError([] {
              trainerConfigFromYaml("model:\n  group_norm: true\n");
            }).find("'model.group_norm' was removed"),
            std::string::npos);
  EXPECT_EQ(trainerConfigToYaml(TrainerConfig()).find("group_norm"), std::string::npos);
}

TEST(TrainerConfig, UnknownKeysAreRefusedByName) {
  EXPECT_NE(configError([] { trainerConfigFromYaml("stepz: 10\n"); }).find("'stepz'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              trainerConfigFromYaml("optim:\n  learning_rate: 0.1\n");
            }).find("'optim.learning_rate'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              trainerConfigFromYaml("loss:\n  augment:\n    hflip: 0.5\n");
            }).find("'loss.augment.hflip'"),
            std::string::npos);
  TrainerConfig c;
  EXPECT_NE(configError([&] { applyOverride(c, "model.hiden=3"); }).find("'model.hiden'"),
            std::string::npos);
}

TEST(TrainerConfig, OutOfRangeValuesAreRefusedByName) {
  EXPECT_NE(configError([] { trainerConfigFromYaml("optim:\n  lr: -1\n"); }).find("'optim.lr'"),
            std::string::npos);
  EXPECT_NE(configError([] { trainerConfigFromYaml("threads: 0\n"); }).find("'threads'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              trainerConfigFromYaml("loss:\n  temperature: 0\n");
            }).find("'loss.temperature'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              trainerConfigFromYaml("model:\n  demo_encoder: lstm\n");
            }).find("'model.demo_encoder'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              trainerConfigFromYaml("model:\n  conv_strides: [2, 2]\n");
            }).find("'model.conv_strides'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              trainerConfigFromYaml("model:\n  input_scale: 0\n");
            }).find("'model.input_scale'"),
            std::string::npos);
  EXPECT_NE(configError([] { trainerConfigFromYaml("seed: -1\n"); }).find("'seed'"),
            std::string::npos);
  EXPECT_NE(configError([] { trainerConfigFromYaml("steps: many\n"); }).find("'steps'"),
            std::string::npos);
  TrainerConfig c;
  EXPECT_NE(configError([&] { applyOverride(c, "optim.batch_size=1"); }).find("'optim.batch_size'"),
            std::string::npos);
}

TEST(TrainerConfig, OverridesUseTheSameParser) {
  TrainerConfig c;
  applyOverride(c, "optim.lr=3e-4");
  applyOverride(c, "loss.contrastive_weight=0");
  applyOverride(c, "model.conv_channels=[8, 8, 16, 16, 16]");
  applyOverride(c, "run_dir=/tmp/a=b");  // only the first '=' splits
  EXPECT_DOUBLE_EQ(c.optim.lr, 3e-4);
  EXPECT_DOUBLE_EQ(c.loss.contrastive_weight, 0.0);
  EXPECT_EQ(c.model.conv_channels, (std::vector<int>{8, 8, 16, 16, 16}));
  EXPECT_EQ(c.run_dir, "/tmp/a=b");
  EXPECT_THROW(applyOverride(c, "model=3"), ConfigError);
  EXPECT_THROW(applyOverride(c, "novalue"), ConfigError);
}

TEST(TrainerConfig, ShippedConfigsLoad) {
  // Tests run in the package directory.
  for (const char* path : {"config/pointmass.yaml", "config/pinpad.yaml",
                           "config/pointmass_paper.yaml", "config/pinpad_paper.yaml"}) {
    TrainerConfig c;
    EXPECT_NO_THROW(c = loadTrainerConfig(path)) << path;
  }
  const TrainerConfig paper = loadTrainerConfig("config/pointmass_paper.yaml");
  EXPECT_DOUBLE_EQ(paper.optim.lr, 1e-3);
  EXPECT_EQ(paper.optim.warmup_steps, 4000);
  EXPECT_EQ(paper.steps, 200000);
  EXPECT_DOUBLE_EQ(paper.loss.contrastive_weight, 10.0);
  const TrainerConfig pinpad = loadTrainerConfig("config/pinpad_paper.yaml");
  EXPECT_DOUBLE_EQ(pinpad.optim.lr, 3e-4);
  EXPECT_EQ(pinpad.steps, 60000);
}
