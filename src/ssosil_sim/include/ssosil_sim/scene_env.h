#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"
#include "ssosil_sim/scene_spec.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {

// An environment described by a task file (SceneSpec) over a MuJoCo model of the user's
// own: a fixed camera rendered offscreen, actions mapped onto named actuators or the
// effector's velocity, objects placed
// and dressed from the file's palette at every reset, tasks reaching one goal or several in
// order. Success: the effector has stayed within success.radius of the last goal for
// success.hold_steps consecutive steps (earlier goals of a sequence count when the effector
// comes within the radius). Deterministic by seed, like the built-ins; no episode before the
// first reset().
class SceneEnv : public Env {
 public:
  // Uses config's render_backend, shadows and end_on_success; the step limit, hold steps,
  // frame skip and image size are the file's. Throws ConfigError naming the task file and the
  // item for a model MuJoCo refuses or one that lacks a named camera, site, body, geom,
  // joint or actuator; RenderError if no offscreen GL context can be created.
  SceneEnv(const SceneSpec& spec, const EnvConfig& config);
  ~SceneEnv() override;
  SceneEnv(const SceneEnv&) = delete;
  SceneEnv& operator=(const SceneEnv&) = delete;

  std::string name() const override;
  int numTasks() const override;
  std::string taskName(int task_id) const override;
  ActionType actionType() const override;
  int actionDim() const override;
  int maxSteps() const override;
  int successHoldSteps() const override;
  double successRadius() const override;
  int imageWidth() const override;
  int imageHeight() const override;
  double stepSeconds() const override;
  double cameraFovyDeg() const override;

  void reset(int task_id, std::uint32_t seed) override;
  ActionCheck step(const Action& action) override;
  const Image& image() override;
  EnvState state() const override;

  const SceneSpec& spec() const;
  // The id of a task name; throws UnknownTaskError listing the names.
  int taskId(const std::string& task_name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssosil_sim
