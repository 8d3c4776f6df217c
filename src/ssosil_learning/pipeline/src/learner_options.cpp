#include "ssosil_learning/pipeline/learner_options.h"

#include <string>

#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {

void LearnerNodeOptions::validate() const {
  if (config.empty()) throw ConfigError("~config (trainer YAML) is required");
  if (dataset.empty()) throw ConfigError("~dataset (demo bag directory) is required");
  if (run_dir.empty()) throw ConfigError("~run_dir is required");
  if (!(labelled_fraction > 0.0 && labelled_fraction <= 1.0))
    throw ConfigError("~labelled_fraction must be in (0, 1], got " +
                      std::to_string(labelled_fraction));
  if (steps < 0) throw ConfigError("~steps must be >= 0 (0 = the config's)");
  if (threads < 0) throw ConfigError("~threads must be >= 0 (0 = the config's)");
  try {
    PipelineOptions p = pipeline;
    p.dir = run_dir;
    p.validate();
  } catch (const ConfigError& e) {
    // "pipeline: k must be ..." -> "~k must be ...": each setting is the parameter of its name.
    std::string what = e.what();
    const std::string prefix = "pipeline: ";
    if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    bool names_a_setting = false;
    visitPipelineSettings(pipeline, [&](const char* key, const auto&, const char*) {
      names_a_setting = names_a_setting || what.rfind(std::string(key) + " ", 0) == 0;
    });
    throw ConfigError(names_a_setting ? "~" + what : "learner: " + what);
  }
  if (!(progress_period > 0.0)) throw ConfigError("~progress_period must be > 0");
  try {
    distributed.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("~workers, ~rank, ~store: ") + e.what());
  }
}

}  // namespace ssosil_learning
