// Uses both installed cores from another workspace: loads a demo dataset (content digests
// checked) and steps the pointmass sim once (its MuJoCo model found in the install space).
#include <cstdio>
#include <exception>

#include <ssosil_learning/data/demo_dataset.h>
#include <ssosil_sim/env.h>
#include <ssosil_sim/env_config.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: overlay_check DATASET_DIR\n");
    return 2;
  }
  try {
    const auto ds = ssosil_learning::DemoDataset::load(argv[1]);
    std::size_t verified = 0;
    for (std::size_t i = 0; i < ds.numEpisodes(); ++i) verified += ds.episode(i).verified;
    ssosil_sim::EnvConfig config;
    config.env = "pointmass";
    auto env = ssosil_sim::makeEnv(config);
    env->reset(0, 1);
    std::printf("overlay_check: %zu %s demos (%zu verified), pointmass sim with %d tasks\n",
                ds.numEpisodes(), ds.env().c_str(), verified, env->numTasks());
    return ds.numEpisodes() > 0 && verified == ds.numEpisodes() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "overlay_check: %s\n", e.what());
    return 1;
  }
}
