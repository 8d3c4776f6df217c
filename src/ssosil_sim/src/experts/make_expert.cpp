#include <memory>
#include <string>

#include "experts/pin_pad_expert.h"
#include "experts/point_mass_expert.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/expert.h"

namespace ssosil_sim {

std::unique_ptr<Expert> makeExpert(const std::string& env) {
  if (env == "pointmass") return makePointMassExpert();
  if (env == "pinpad") return makePinPadExpert();
  throw ConfigError("unknown env '" + env + "': expected pointmass or pinpad");
}

}  // namespace ssosil_sim
