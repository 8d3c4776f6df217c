#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <ssosil_testing/fuzz.h>

#include "fuzz_targets.h"
#include "ssosil_learning/data/robot_config.h"
#include "ssosil_learning/util/errors.h"

namespace ssosil_learning {
namespace fuzz {
namespace {

void check(bool ok, const std::string& promise) {
  if (!ok) throw std::logic_error("robot file: " + promise);
}

// Raw values from the bytes after the file: NaN, infinities and huge values included.
template <typename T>
std::vector<T> take(const std::uint8_t*& at, const std::uint8_t* end, int count) {
  std::vector<T> values(static_cast<std::size_t>(count));
  for (T& v : values) {
    std::uint8_t bytes[sizeof(T)] = {};
    const std::size_t n = std::min<std::size_t>(sizeof(T), static_cast<std::size_t>(end - at));
    std::memcpy(bytes, at, n);
    at += n;
    std::memcpy(&v, bytes, sizeof(T));
  }
  return values;
}

void checkCommand(const CommandMapping& mapping, const std::vector<float>& action) {
  const auto command = mapping.toCommand(action.data());
  if (!command) return;  // NaN/inf or an index without a move: nothing is sent
  check(static_cast<int>(command->size()) == mapping.slots, "a command has every slot");
  for (const double v : *command) check(std::isfinite(v), "a command is finite");
  for (const CommandDimension& d : mapping.dimensions)
    check(std::abs((*command)[d.slot]) <= d.limit, "a command is within its limit");
  std::string error;
  const auto back = mapping.toAction(*command, &error);
  check(back.has_value(), "a command the file makes reads back as an action (" + error + ")");
  if (mapping.discrete()) {
    const auto& move = mapping.moves.at(static_cast<std::size_t>((*back)[0]));
    for (int s = 0; s < mapping.slots; ++s)
      check(std::abs(move[s] - (*command)[s]) <= 1e-6 * std::max(1.0, std::abs(move[s])),
            "a move reads back as a move of the same command");
  }
}

void checkAction(const CommandMapping& mapping, const std::vector<double>& command) {
  std::string error;
  const auto action = mapping.toAction(command, &error);
  if (!action) {
    check(!error.empty(), "a refused command says why");
    return;
  }
  check(static_cast<int>(action->size()) == mapping.actionDim(), "an action has actionDim values");
  for (const float a : *action) {
    if (mapping.discrete())
      check(a >= 0 && a < static_cast<float>(mapping.moves.size()) && a == std::floor(a),
            "a discrete action is a move's index");
    else
      check(a >= -1.0f && a <= 1.0f, "a continuous action is within [-1, 1]");
  }
}

}  // namespace

int robotConfig(const std::uint8_t* data, std::size_t size) {
  const std::uint8_t* end = data + size;
  const std::uint8_t* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::string yaml(reinterpret_cast<const char*>(data),
                         static_cast<std::size_t>((nul ? nul : end) - data));
  RobotConfig robot;
  try {
    robot = robotConfigFromYaml(yaml, "fuzz.yaml");
  } catch (const ConfigError&) {
    return 0;
  }
  const CommandMapping& mapping = robot.command;
  check(mapping.actionDim() >= 1 && mapping.slots >= 1, "an accepted file maps something");
  const std::uint8_t* at = nul ? nul + 1 : end;
  while (at < end) {
    const std::uint8_t which = *at++;
    if (which & 1)
      checkAction(mapping, take<double>(at, end, mapping.slots));
    else
      checkCommand(mapping, take<float>(at, end, mapping.actionDim()));
  }
  return 0;
}

}  // namespace fuzz
}  // namespace ssosil_learning

SSOSIL_FUZZ_ENTRY(ssosil_learning::fuzz::robotConfig)
