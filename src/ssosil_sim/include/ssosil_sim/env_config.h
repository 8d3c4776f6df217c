#pragma once

#include <string>

namespace ssosil_sim {

struct EnvConfig {
  std::string env = "pointmass";  // "pointmass", "pinpad" or "scene"
  // env "scene": the task file (SceneSpec). The file decides the image size, step limit,
  // success rule and frame skip; render_backend, shadows and end_on_success apply.
  std::string scene;

  // pointmass
  std::string model_path;  // MJCF; empty = the installed models/point_mass.xml
  int image_size = 64;     // square image, pixels
  int max_steps = 50;      // step limit (steps)
  // Success: the agent's centre has stayed within the target's radius for this many
  // consecutive steps (the reaching benchmarks' rule: hold on the goal, not end on it).
  int success_hold_steps = 10;
  // The episode ends as soon as it succeeds; false runs every episode to max_steps (the
  // evaluation does, so that the "ends on the target" rate can be read off the same trials).
  bool end_on_success = true;
  int frame_skip = 10;                  // physics steps per action
  bool shadows = false;                 // shadows and reflections are off by default (speed)
  std::string render_backend = "auto";  // "auto" (EGL, then OSMesa), "egl", "osmesa"

  // pinpad
  int pinpad_max_steps = 60;  // step limit

  // Throws ConfigError naming the field.
  void validate() const;
};

}  // namespace ssosil_sim
