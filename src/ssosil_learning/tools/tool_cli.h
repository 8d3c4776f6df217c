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
    std::cerr << name << ": " << e.what() << "\n";
    return 1;
  }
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
