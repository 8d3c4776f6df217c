#pragma once

// Test support for the node tests: a tiny checkpoint trained in seconds on copies of the
// sample bags, so a node test has a real model to load.

#include <filesystem>
#include <set>
#include <string>

#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/data/labels.h"
#include "ssosil_learning/train/trainer.h"

namespace ssosil_learning {
namespace test {

// Trains 10 steps of a small model for `env` on two copies of each sample bag in
// <samples>/<env> (so every task has a pair), all labelled, the other tasks held out.
// Returns the run dir (<dir>/run_<env>).
inline std::string trainTinyCheckpoint(const std::string& env, const std::string& samples,
                                       const std::string& dir) {
  namespace fs = std::filesystem;
  const std::string data = dir + "/data_" + env;
  fs::create_directories(data);
  LabelSet labels;
  labels.env = env;
  std::set<int> tasks;
  for (const auto& e : fs::directory_iterator(samples + "/" + env)) {
    if (e.path().extension() != ".bag") continue;
    const std::string name = e.path().stem().string();  // <env>_taskTT_seedSSSSSS
    const int task = std::stoi(name.substr(name.find("_task") + 5, 2));
    for (int copy = 0; copy < 2; ++copy) {
      const std::string file = name + "_copy" + std::to_string(copy) + ".bag";
      fs::copy_file(e.path(), data + "/" + file);
      labels.labelled.push_back({file, task});
    }
    tasks.insert(task);
  }
  for (int t = 0; t < numTasksForEnv(env); ++t)
    if (!tasks.count(t)) labels.held_out_tasks.push_back(t);
  labels.save(data + "/labels.yaml");
  ExperimentConfig c;
  c.env = env;
  c.threads = 1;
  c.steps = 10;
  c.checkpoint_every = 0;
  c.plot_script = "none";
  c.resume = false;
  c.dataset_dir = data;
  c.labels_file = data + "/labels.yaml";
  c.run_dir = dir + "/run_" + env;
  c.model.conv_channels = {8, 8, 8, 8, 8};
  c.model.conv_strides = {2, 2, 1, 1, 1};
  c.model.feature_dim = 16;
  c.model.embedding_dim = 8;
  c.model.hidden = 16;
  c.model.d_model = 16;
  c.model.max_demo_frames = 4;
  c.optim.batch_size = 8;
  c.optim.warmup_steps = 2;
  if (env == "pinpad") {
    c.model.frame_stack = 1;
    c.model.image_size = 16;
    c.model.demo_encoder = "transformer";
  } else {
    c.model.image_size = 16;
    c.model.conv_film = true;
  }
  Trainer trainer(c);
  trainer.run({});
  return c.run_dir;
}

}  // namespace test
}  // namespace ssosil_learning
