#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ssosil_sim/env_config.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {

// One benchmark environment. Deterministic: the same seed, task and actions give
// bit-identical images and states. Not thread-safe.
class Env {
 public:
  virtual ~Env() = default;

  virtual std::string name() const = 0;  // "pointmass", "pinpad" or a scene file's name
  virtual int numTasks() const = 0;
  virtual std::string taskName(int task_id) const = 0;  // throws UnknownTaskError
  virtual ActionType actionType() const = 0;
  virtual int actionDim() const = 0;  // 2 (continuous) or 5 (number of discrete actions)
  virtual int maxSteps() const = 0;
  // Consecutive steps on the goal that make a success; 0 where the rule does not apply.
  virtual int successHoldSteps() const { return 0; }
  // Distance to the goal (m) within which a step counts toward the hold; 0 where unused.
  virtual double successRadius() const { return 0.0; }
  virtual int imageWidth() const = 0;
  virtual int imageHeight() const = 0;
  // Vertical field of view of the camera (degrees), for camera_info.
  virtual double cameraFovyDeg() const { return 45.0; }
  // Simulated seconds one step advances (sim-time stamps and /clock).
  virtual double stepSeconds() const { return 0.1; }

  // Starts an episode. Throws UnknownTaskError for a bad task id and leaves the current
  // episode untouched in that case.
  virtual void reset(int task_id, std::uint32_t seed) = 0;

  // Applies one action (hot path: no throw). Returns what was done with it; a rejected
  // action does not advance the episode.
  virtual ActionCheck step(const Action& action) = 0;

  // The observation of the current step.
  virtual const Image& image() = 0;
  virtual EnvState state() const = 0;

  bool done() const { return state().done; }
  bool success() const { return state().success; }
};

// Creates "pointmass", "pinpad" or a scene env from config.scene. Throws ConfigError for an
// unknown name or a bad scene file, RenderError if the renderer cannot be set up.
std::unique_ptr<Env> makeEnv(const EnvConfig& config);

}  // namespace ssosil_sim
