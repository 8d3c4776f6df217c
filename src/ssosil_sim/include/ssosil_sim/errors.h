#pragma once

#include <stdexcept>
#include <string>

namespace ssosil_sim {

// Base of every exception the simulation core throws.
class SimError : public std::runtime_error {
 public:
  explicit SimError(const std::string& what) : std::runtime_error(what) {}
};

// Bad configuration (unknown env name, out-of-range option).
class ConfigError : public SimError {
 public:
  explicit ConfigError(const std::string& what) : SimError(what) {}
};

// A task id outside [0, numTasks()).
class UnknownTaskError : public SimError {
 public:
  explicit UnknownTaskError(const std::string& what) : SimError(what) {}
};

// Model load or offscreen rendering could not be set up.
class RenderError : public SimError {
 public:
  explicit RenderError(const std::string& what) : SimError(what) {}
};

}  // namespace ssosil_sim
