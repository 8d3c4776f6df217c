#pragma once
// The fuzz targets of ssosil_learning (see ssosil_testing/fuzz.h): each returns 0 for an
// input refused with the documented error or accepted consistently, and throws
// std::logic_error naming the broken promise otherwise.

#include <cstddef>
#include <cstdint>

namespace ssosil_learning {
namespace fuzz {

// A demo bag of any layout (the recorder's, a stock `rosbag record` one, a robot's Twist
// commands): counted, its info read, its episode read; a refusal is a std::exception, as the
// dataset reports it per bag; an accepted episode is whole (every frame written into its slot,
// one finite action per step, a digest only when verified).
int bagReader(const std::uint8_t* data, std::size_t size);

// A labels file: refused with DataError, or saved and loaded again unchanged.
int labelsFile(const std::uint8_t* data, std::size_t size);

// An experiment config (YAML), then `--set` overrides, one per line after a NUL byte: refused
// with ConfigError, or written out and read back unchanged.
int experimentConfig(const std::uint8_t* data, std::size_t size);

// A robot file (YAML), then raw action and command values after a NUL byte: refused with
// ConfigError; accepted, every command it makes is within its limits and reads back as an
// action, every action it reads from a command is within [-1, 1] or one of its moves.
int robotConfig(const std::uint8_t* data, std::size_t size);

}  // namespace fuzz
}  // namespace ssosil_learning
