#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

#include <ssosil_testing/fuzz.h>

#include "fuzz_targets.h"
#include "ssosil_learning/config/experiment_config.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace fuzz {

int experimentConfig(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string yaml = input.substr(0, nul);
  ExperimentConfig config;
  try {
    config = experimentConfigFromYaml(yaml);
    if (nul != std::string::npos) {
      std::istringstream overrides(input.substr(nul + 1));
      for (std::string line; std::getline(overrides, line);) applyOverride(config, line);
    }
  } catch (const ConfigError&) {
    return 0;
  }
  const std::string written = experimentConfigToYaml(config);
  ExperimentConfig back;
  try {
    back = experimentConfigFromYaml(written);
  } catch (const ConfigError& e) {
    throw std::logic_error(
        std::string("experiment config: an accepted config, written out, is refused: ") + e.what());
  }
  if (experimentConfigToYaml(back) != written)
    throw std::logic_error("experiment config: written out and read back, the config changed");
  return 0;
}

}  // namespace fuzz
}  // namespace ssosil_learning

SSOSIL_FUZZ_ENTRY(ssosil_learning::fuzz::experimentConfig)
