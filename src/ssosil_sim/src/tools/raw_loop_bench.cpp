// ROS-free throughput check of the core loop: reset, expert act, step and image, as the
// sim node does them but without any messaging. bench/sim_bench.sh runs it beside the node.
//
//   raw_loop_bench --env pointmass|pinpad|scene [--scene TASK_FILE] --steps N --seed S
//                  [--render-backend auto|egl|osmesa]
//
// Prints: raw_loop env=<env> steps=<N> seconds=<t> steps_per_s=<r>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"
#include "ssosil_sim/expert.h"

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: raw_loop_bench --env pointmass|pinpad|scene [--scene TASK_FILE] --steps N "
               "--seed S [--render-backend auto|egl|osmesa]\n");
}

}  // namespace

int main(int argc, char** argv) {
  ssosil_sim::EnvConfig config;
  long steps = 10000;
  std::uint32_t seed = 0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (i + 1 >= argc) {
        usage();
        return 2;
      }
      const std::string value = argv[++i];
      if (arg == "--env") {
        config.env = value;
      } else if (arg == "--scene") {
        config.scene = value;
      } else if (arg == "--steps") {
        steps = std::stol(value);
      } else if (arg == "--seed") {
        seed = static_cast<std::uint32_t>(std::stoul(value));
      } else if (arg == "--render-backend") {
        config.render_backend = value;
      } else {
        usage();
        return 2;
      }
    }
    if (steps <= 0) {
      usage();
      return 2;
    }

    auto env = ssosil_sim::makeEnv(config);
    auto expert = ssosil_sim::makeExpert(env->name(), config.scene);
    std::uint64_t checksum = 0;  // keeps the image reads from being optimised away
    std::uint32_t episode = 0;
    auto startEpisode = [&]() {
      const std::uint32_t episode_seed = seed + episode;
      env->reset(static_cast<int>(episode % env->numTasks()), episode_seed);
      expert->reset(episode_seed);
      ++episode;
    };

    const auto start = std::chrono::steady_clock::now();
    startEpisode();
    for (long i = 0; i < steps; ++i) {
      if (env->done()) startEpisode();
      env->step(expert->act(env->state()));
      checksum += env->image().rgb[0];
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("raw_loop env=%s steps=%ld seconds=%.3f steps_per_s=%.1f\n", env->name().c_str(),
                steps, seconds, steps / seconds);
    return checksum == 0xFFFFFFFFFFFFFFFFull ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "raw_loop_bench: %s\n", e.what());
    return 1;
  }
}
