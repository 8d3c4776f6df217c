#pragma once

// Command-line handling shared by the ROS-free tools, on CLI11: unknown options, missing
// values and malformed numbers are errors, never silently ignored, and every tool ends the
// same way: --help prints the help (exit 0); a usage error prints "<tool>: what" and
// "(see <tool> --help)"; any other error "<tool>: what" (exit 1).

#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace ssosil_learning {
namespace cli {

// A tool's own check of its arguments, reported like CLI11's.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

// Parses argv into `app`'s options, then runs `body` (returns the exit status).
// `usage_exit` is the status of a usage error.
template <class Body>
int runTool(CLI::App& app, int argc, char** argv, Body&& body, int usage_exit = 1) {
  const std::string name = app.get_name();
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return 0;
    } catch (const CLI::ParseError& e) {
      throw UsageError(e.what());
    }
    return body();
  } catch (const UsageError& e) {
    std::cerr << name << ": " << e.what() << "\n(see " << name << " --help)\n";
    return usage_exit;
  } catch (const std::exception& e) {
    // A core error may name the tool's layer already ("pipeline: rounds must be ...").
    const std::string what = e.what();
    std::cerr << (what.rfind(name + ": ", 0) == 0 ? "" : name + ": ") << what << "\n";
    return 1;
  }
}

// A setting named `key` (snake_case) as the flag --key-with-dashes: a bool as a flag, any
// other type as an option showing its default.
inline std::string flagName(const std::string& key) {
  std::string flag = "--" + key;
  for (char& c : flag)
    if (c == '_') c = '-';
  return flag;
}
inline CLI::Option* addSetting(CLI::App& app, const char* key, bool& field, const char* help) {
  return app.add_flag(flagName(key), field, help);
}
template <class T>
CLI::Option* addSetting(CLI::App& app, const char* key, T& field, const char* help) {
  return app.add_option(flagName(key), field, help)->capture_default_str();
}

// The visitor's callback that adds every setting it lists as a flag, e.g.
//   visitPipelineSettings(options, cli::settingFlags(app));
inline auto settingFlags(CLI::App& app) {
  return
      [&app](const char* key, auto& field, const char* help) { addSetting(app, key, field, help); };
}

// `--set key=value`, repeatable; each occurrence takes one value.
inline CLI::Option* addOverrides(CLI::App& app, std::vector<std::string>& overrides) {
  return app
      .add_option("--set", overrides,
                  "config override, repeatable: dotted key=value, e.g. --set optim.lr=3e-4 "
                  "--set loss.contrastive_weight=0 (later wins)")
      ->allow_extra_args(false);
}

}  // namespace cli
}  // namespace ssosil_learning
