#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "ssosil_sim/types.h"

namespace ssosil_sim {

// A scripted expert acting from privileged state.
class Expert {
 public:
  virtual ~Expert() = default;
  // Re-seeds the expert's noise / tie-break generator; call at every episode start.
  virtual void reset(std::uint32_t seed) = 0;
  virtual Action act(const EnvState& state) = 0;
};

// "pointmass": PD controller toward the target with small Gaussian noise.
// "pinpad": shortest path to the next pad of the task avoiding other pads, random tie-breaks.
// A scene env (any other name): the generic Jacobian expert of the scene file `scene`, which
// must name that env. Throws ConfigError for an unknown env name, a missing or bad scene file.
std::unique_ptr<Expert> makeExpert(const std::string& env, const std::string& scene = "");

}  // namespace ssosil_sim
