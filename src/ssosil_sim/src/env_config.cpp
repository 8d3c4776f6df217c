#include "ssosil_sim/env_config.h"

#include <string>

#include "ssosil_sim/errors.h"

namespace ssosil_sim {

void EnvConfig::validate() const {
  if (env != "pointmass" && env != "pinpad" && env != "scene") {
    throw ConfigError("unknown env '" + env + "': expected pointmass, pinpad or scene");
  }
  if (env == "scene" && scene.empty()) {
    throw ConfigError("env scene needs a scene file (scene:=PATH/task.yaml)");
  }
  if (image_size < 16 || image_size > 512) {
    throw ConfigError("image_size must be in [16, 512], got " + std::to_string(image_size));
  }
  if (max_steps <= 0) {
    throw ConfigError("max_steps must be > 0, got " + std::to_string(max_steps));
  }
  if (success_hold_steps <= 0 || success_hold_steps > max_steps) {
    throw ConfigError("success_hold_steps must be in [1, max_steps = " + std::to_string(max_steps) +
                      "], got " + std::to_string(success_hold_steps));
  }
  if (frame_skip <= 0) {
    throw ConfigError("frame_skip must be > 0, got " + std::to_string(frame_skip));
  }
  if (render_backend != "auto" && render_backend != "egl" && render_backend != "osmesa") {
    throw ConfigError("render_backend must be auto, egl or osmesa, got '" + render_backend + "'");
  }
}

}  // namespace ssosil_sim
