#include <memory>

#include "ssosil_sim/env.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/pin_pad_env.h"
#include "ssosil_sim/point_mass_env.h"
#include "ssosil_sim/scene_env.h"
#include "ssosil_sim/scene_spec.h"

namespace ssosil_sim {

std::unique_ptr<Env> makeEnv(const EnvConfig& config) {
  config.validate();  // also rejects unknown env names with the message below
  if (config.env == "pointmass") return std::make_unique<PointMassEnv>(config);
  if (config.env == "pinpad") return std::make_unique<PinPadEnv>(config);
  if (config.env == "scene") return std::make_unique<SceneEnv>(loadSceneSpec(config.scene), config);
  throw ConfigError("unknown env '" + config.env + "': expected pointmass, pinpad or scene");
}

}  // namespace ssosil_sim
