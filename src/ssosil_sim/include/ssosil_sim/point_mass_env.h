#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {
namespace point_mass {

// Goal objects: 2 shapes x 5 colours; object id = shape * NUM_COLOURS + colour. Task t is
// "go to object t".
constexpr int NUM_SHAPES = 2;   // 0 cube, 1 cylinder
constexpr int NUM_COLOURS = 5;  // 0 red, 1 green, 2 blue, 3 yellow, 4 magenta
constexpr int NUM_OBJECTS = NUM_SHAPES * NUM_COLOURS;
constexpr int NUM_TASKS = NUM_OBJECTS;

// Half-size of an object (m): the success radius around the target's centre.
constexpr double OBJECT_RADIUS = 0.1;
// The floor spans [-ARENA_HALF_SIZE, ARENA_HALF_SIZE] in x and y (m).
constexpr double ARENA_HALF_SIZE = 1.0;
// The shipped model's camera "top": at (0, 0, CAMERA_HEIGHT) m looking straight down, image
// right = +x and image up = +y, vertical field of view CAMERA_FOVY_DEG (camera_info, tf).
constexpr double CAMERA_HEIGHT = 2.7;
constexpr double CAMERA_FOVY_DEG = 45.0;

inline int objectShape(int object_id) { return object_id / NUM_COLOURS; }
inline int objectColour(int object_id) { return object_id % NUM_COLOURS; }
inline int objectId(int shape, int colour) { return shape * NUM_COLOURS + colour; }

std::string shapeName(int shape);  // "cube", "cylinder"
// The rgba (each in [0, 1]) the renderer gives a colour; grey for an unknown one.
std::array<float, 4> colourRgba(int colour);
std::string colourName(int colour);     // "red", ...
std::string objectName(int object_id);  // "red cube"; throws UnknownTaskError if out of range

}  // namespace point_mass

// Semantic goal navigation in MuJoCo: a point mass on a walled floor, a target and a
// distractor that differs from it in shape and colour, a fixed top-down RGB camera rendered
// offscreen (EGL or OSMesa). Success means the agent's centre has stayed within
// OBJECT_RADIUS of the target for config.success_hold_steps consecutive steps; the episode
// ends then (unless config.end_on_success is false) or after config.max_steps steps.
// As for PinPadEnv, there is no episode before the first reset(): done() is true, step()
// rejects every action and image() is black.
class PointMassEnv : public Env {
 public:
  // Throws ConfigError for a bad config, RenderError if the model cannot be loaded or no
  // offscreen GL context can be created.
  explicit PointMassEnv(const EnvConfig& config);
  ~PointMassEnv() override;
  PointMassEnv(const PointMassEnv&) = delete;
  PointMassEnv& operator=(const PointMassEnv&) = delete;

  std::string name() const override;
  int numTasks() const override;
  std::string taskName(int task_id) const override;
  ActionType actionType() const override;
  int actionDim() const override;
  int maxSteps() const override;
  int successHoldSteps() const override;
  double successRadius() const override { return point_mass::OBJECT_RADIUS; }
  int imageWidth() const override;
  int imageHeight() const override;

  void reset(int task_id, std::uint32_t seed) override;
  ActionCheck step(const Action& action) override;
  const Image& image() override;
  EnvState state() const override;

  // "egl" or "osmesa": the GL backend in use.
  const std::string& renderBackend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssosil_sim
