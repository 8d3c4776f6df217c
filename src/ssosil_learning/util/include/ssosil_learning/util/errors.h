#pragma once

#include <stdexcept>
#include <string>

namespace ssosil_learning {

// Base of every exception the learning core throws.
class LearningError : public std::runtime_error {
 public:
  explicit LearningError(const std::string& what) : std::runtime_error(what) {}
};

// A broken dataset, bag or labels file; the message names the file and the problem.
class DataError : public LearningError {
 public:
  explicit DataError(const std::string& what) : LearningError(what) {}
};

// An unknown key or out-of-range value in a config; the message names the key.
class ConfigError : public LearningError {
 public:
  explicit ConfigError(const std::string& what) : LearningError(what) {}
};

// A missing, corrupt or incompatible checkpoint.
class CheckpointError : public LearningError {
 public:
  explicit CheckpointError(const std::string& what) : LearningError(what) {}
};

}  // namespace ssosil_learning
