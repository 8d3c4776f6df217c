#pragma once

// Minimal command-line parsing shared by the ROS-free tools (header-only, so each tool stays
// one .cpp). Unknown options and missing values are errors, never silently ignored.

#include <cerrno>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssosil_learning {
namespace cli {

class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // --name VALUE or --name=VALUE
  std::set<std::string> flags;                // --name
  bool help = false;

  bool has(const std::string& name) const { return values.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback) const {
    const auto it = values.find(name);
    return it == values.end() ? fallback : it->second;
  }
  bool flag(const std::string& name) const { return flags.count(name) > 0; }
};

// `with_value` and `flag_names` list the accepted options without their leading "--".
inline Args parseArgs(int argc, char** argv, const std::set<std::string>& with_value,
                      const std::set<std::string>& flag_names) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      a.help = true;
      continue;
    }
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
      a.positional.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::string value;
    bool has_value = false;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    if (flag_names.count(name)) {
      if (has_value) throw UsageError("--" + name + " takes no value");
      a.flags.insert(name);
    } else if (with_value.count(name)) {
      if (!has_value) {
        if (i + 1 >= argc) throw UsageError("--" + name + " needs a value");
        value = argv[++i];
      }
      a.values[name] = value;
    } else {
      throw UsageError("unknown option --" + name);
    }
  }
  return a;
}

inline double toDouble(const std::string& name, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0)
    throw UsageError("--" + name + ": '" + text + "' is not a number");
  return v;
}

inline long toLong(const std::string& name, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0)
    throw UsageError("--" + name + ": '" + text + "' is not an integer");
  return v;
}

// "9" or "9,8" -> {9, 8}.
inline std::vector<int> toIntList(const std::string& name, const std::string& text) {
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    out.push_back(static_cast<int>(toLong(name, item)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace cli
}  // namespace ssosil_learning
