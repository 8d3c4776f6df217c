#include "ssosil_learning/policy/policy_options.h"

#include <filesystem>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

void PolicyNodeOptions::validate() const {
  if (demo_topic_prefix.empty()) throw ConfigError("~demo_topic_prefix must not be empty");
  if (sim_ns.empty()) throw ConfigError("~sim_ns must not be empty");
  if (threads < 0) throw ConfigError("~threads must be >= 0 (0: torch's default)");
  if (image_width < 0 || image_height < 0 || (image_width == 0) != (image_height == 0))
    throw ConfigError("~image_width and ~image_height must both be > 0 or both 0");
  if (!(stuck_timeout > 0)) throw ConfigError("~stuck_timeout must be > 0");
  if (!(demo_gap > 0)) throw ConfigError("~demo_gap must be > 0");
  if (!(demo_timeout > 0)) throw ConfigError("~demo_timeout must be > 0");
  if (!(status_period > 0)) throw ConfigError("~status_period must be > 0");
  if (episodes < 0) throw ConfigError("~episodes must be >= 0");
  if (episodes > 0 && checkpoint.empty()) throw ConfigError("~episodes > 0 needs ~checkpoint");
  if (episodes > 0 && demos.empty() && task < 0)
    throw ConfigError("~episodes > 0 without ~demo needs ~task (or play a demo and set ~task)");
  if (seed < -1 || seed > 4294967295L) throw ConfigError("~seed must be -1 or in [0, 2^32)");
  if (cameraMode() && episodes > 0)
    throw ConfigError(
        "~episodes > 0 needs the sim's resets; in camera mode (~robot or ~camera_topic) an "
        "episode runs from policy/start to policy/stop");
  if (!(rate >= 0)) throw ConfigError("~rate must be >= 0 (0: act on every frame)");
  if (!(frame_timeout > 0)) throw ConfigError("~frame_timeout must be > 0");
  if (image_transport != "raw" && image_transport != "compressed")
    throw ConfigError("~image_transport is '" + image_transport + "': raw or compressed");
  if (exit_when_done && episodes == 0)
    throw ConfigError("~exit_when_done needs ~episodes > 0 (otherwise the node never finishes)");
}

std::string resolvePath(const std::string& base_dir, const std::string& path) {
  if (path.empty() || base_dir.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

}  // namespace ssosil_learning
