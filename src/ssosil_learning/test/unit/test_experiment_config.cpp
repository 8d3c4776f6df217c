#include <gtest/gtest.h>

#include <string>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/util/errors.h"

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

TEST(ExperimentConfig, DefaultsAreValidAndRoundTrip) {
  ExperimentConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.threads, 2);
  EXPECT_EQ(c.model.hidden, 128);
  EXPECT_EQ(c.model.film_blocks, 3);
  EXPECT_DOUBLE_EQ(c.loss.contrastive_weight, 10.0);
  EXPECT_DOUBLE_EQ(c.loss.temperature, 0.1);
  c.optim.lr = 3e-4;
  c.model.conv_channels = {16, 32, 32, 64, 64};
  c.run_dir = "runs/x y";
  const ExperimentConfig back = experimentConfigFromYaml(experimentConfigToYaml(c));
  EXPECT_EQ(experimentConfigToYaml(back), experimentConfigToYaml(c));
  EXPECT_DOUBLE_EQ(back.optim.lr, 3e-4);
  EXPECT_TRUE(back.model == c.model);
  EXPECT_EQ(back.run_dir, "runs/x y");
  // Every architecture and initialisation key takes part in the model check a resume makes.
  for (const char* o :
       {"model.input_scale=4", "model.film_zero_init=true", "model.shared_frame_encoder=false"}) {
    ExperimentConfig d = c;
    applyOverride(d, o);
    EXPECT_TRUE(d.model != c.model) << o;
    EXPECT_TRUE(experimentConfigFromYaml(experimentConfigToYaml(d)).model == d.model) << o;
  }
}

TEST(ExperimentConfig, RemovedOptionsLoadOnlyAtTheirFixedValue) {
  // Checkpoints of earlier versions recorded model.group_norm / coord_conv: false.
  EXPECT_NO_THROW(experimentConfigFromYaml("model:\n  group_norm: false\n  coord_conv: false\n"));
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("model:\n  group_norm: true\n");
            }).find("'model.group_norm' was removed"),
            std::string::npos);
  EXPECT_EQ(experimentConfigToYaml(ExperimentConfig()).find("group_norm"), std::string::npos);
  // Training without imitation was removed the other way round: only true loads.
  EXPECT_NO_THROW(experimentConfigFromYaml("loss:\n  imitation: true\n"));
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("loss:\n  imitation: false\n");
            }).find("'loss.imitation' was removed"),
            std::string::npos);
}

TEST(ExperimentConfig, UnknownKeysAreRefusedByName) {
  EXPECT_NE(configError([] { experimentConfigFromYaml("stepz: 10\n"); }).find("'stepz'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("optim:\n  learning_rate: 0.1\n");
            }).find("'optim.learning_rate'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("loss:\n  augment:\n    hflip: 0.5\n");
            }).find("'loss.augment.hflip'"),
            std::string::npos);
  ExperimentConfig c;
  EXPECT_NE(configError([&] { applyOverride(c, "model.hiden=3"); }).find("'model.hiden'"),
            std::string::npos);
  // A list as a key (YAML allows it) is a ConfigError too, not yaml-cpp's conversion error.
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("optim:\n  ? [lr]\n  : 1\n");
            }).find("a config key that is not a name under 'optim.'"),
            std::string::npos);
}

TEST(ExperimentConfig, OutOfRangeValuesAreRefusedByName) {
  EXPECT_NE(configError([] { experimentConfigFromYaml("optim:\n  lr: -1\n"); }).find("'optim.lr'"),
            std::string::npos);
  EXPECT_NE(configError([] { experimentConfigFromYaml("threads: 0\n"); }).find("'threads'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("loss:\n  temperature: 0\n");
            }).find("'loss.temperature'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("model:\n  demo_encoder: lstm\n");
            }).find("'model.demo_encoder'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("model:\n  conv_strides: [2, 2]\n");
            }).find("'model.conv_strides'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("model:\n  input_scale: 0\n");
            }).find("'model.input_scale'"),
            std::string::npos);
  EXPECT_NE(configError([] { experimentConfigFromYaml("precision: fp16\n"); }).find("'precision'"),
            std::string::npos);
  EXPECT_NE(configError([] { experimentConfigFromYaml("seed: -1\n"); }).find("'seed'"),
            std::string::npos);
  EXPECT_NE(configError([] {
              experimentConfigFromYaml("loss:\n  hue_rotation: 1.5\n");
            }).find("'loss.hue_rotation'"),
            std::string::npos);
  // The oracle's task id cannot follow recoloured states.
  EXPECT_NE(configError([] {
              experimentConfigFromYaml(
                  "model:\n  conditioning: task\nloss:\n  contrastive_weight: 0\n"
                  "  hue_rotation: 0.5\n");
            }).find("'loss.hue_rotation'"),
            std::string::npos);
  EXPECT_NE(configError([] { experimentConfigFromYaml("steps: many\n"); }).find("'steps'"),
            std::string::npos);
  ExperimentConfig c;
  EXPECT_NE(configError([&] { applyOverride(c, "optim.batch_size=1"); }).find("'optim.batch_size'"),
            std::string::npos);
}

TEST(ExperimentConfig, OverridesUseTheSameParser) {
  ExperimentConfig c;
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

TEST(ExperimentConfig, ShippedConfigsLoad) {
  // Tests run in the package directory.
  for (const char* path : {"config/pointmass.yaml", "config/pinpad.yaml",
                           "config/pointmass_paper.yaml", "config/pinpad_paper.yaml"}) {
    ExperimentConfig c;
    EXPECT_NO_THROW(c = loadExperimentConfig(path)) << path;
  }
  const ExperimentConfig paper = loadExperimentConfig("config/pointmass_paper.yaml");
  EXPECT_DOUBLE_EQ(paper.optim.lr, 1e-3);
  EXPECT_EQ(paper.optim.warmup_steps, 4000);
  EXPECT_EQ(paper.steps, 200000);
  EXPECT_DOUBLE_EQ(paper.loss.contrastive_weight, 10.0);
  const ExperimentConfig pinpad = loadExperimentConfig("config/pinpad_paper.yaml");
  EXPECT_DOUBLE_EQ(pinpad.optim.lr, 3e-4);
  EXPECT_EQ(pinpad.steps, 60000);
}
