#include <memory>
#include <string>

#include "experts/pin_pad_expert.h"
#include "experts/point_mass_expert.h"
#include "experts/scene_expert.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/expert.h"
#include "ssosil_sim/scene_spec.h"

namespace ssosil_sim {

std::unique_ptr<Expert> makeExpert(const std::string& env, const std::string& scene) {
  if (env == "pointmass") return makePointMassExpert();
  if (env == "pinpad") return makePinPadExpert();
  if (scene.empty())
    throw ConfigError("unknown env '" + env +
                      "': expected pointmass, pinpad or a scene env with its scene file");
  const SceneSpec spec = loadSceneSpec(scene);
  if (spec.name != env)
    throw ConfigError(scene + ": names env '" + spec.name + "', the sim runs '" + env + "'");
  return makeSceneExpert(spec);
}

}  // namespace ssosil_sim
