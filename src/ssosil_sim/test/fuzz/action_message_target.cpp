#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include <ssosil_msgs/Action.h>
#include <ssosil_testing/fuzz.h>

#include "fuzz_targets.h"
#include "ros_glue/conversions.h"
#include "ssosil_sim/env.h"
#include "ssosil_sim/env_config.h"

namespace ssosil_sim {
namespace fuzz {
namespace {

void check(bool ok, const std::string& promise) {
  if (!ok) throw std::logic_error("action message: " + promise);
}

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : at_(data), end_(data + size) {}
  bool empty() const { return at_ >= end_; }
  template <typename T>
  T take() {
    std::uint8_t bytes[sizeof(T)] = {};
    const std::size_t n = std::min<std::size_t>(sizeof(T), static_cast<std::size_t>(end_ - at_));
    std::memcpy(bytes, at_, n);
    at_ += n;
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

 private:
  const std::uint8_t* at_;
  const std::uint8_t* end_;
};

Env& env(bool pinpad) {
  static const std::unique_ptr<Env> envs[2] = {[] {
                                                 EnvConfig config;
                                                 config.env = "pointmass";
                                                 config.image_size = 16;
                                                 return makeEnv(config);
                                               }(),
                                               [] {
                                                 EnvConfig config;
                                                 config.env = "pinpad";
                                                 return makeEnv(config);
                                               }()};
  return *envs[pinpad ? 1 : 0];
}

ssosil_msgs::Action nextMessage(Bytes& in) {
  ssosil_msgs::Action msg;
  msg.type = in.take<std::uint8_t>() % 4;  // both known types, and unknown ones
  msg.observation_seq = in.take<std::uint32_t>();
  const int values = in.take<std::uint8_t>() % 5;
  for (int i = 0; i < values; ++i) msg.continuous.push_back(in.take<float>());
  msg.discrete = in.take<std::int32_t>();
  return msg;
}

bool finite(const EnvState& s) {
  bool ok = std::isfinite(s.agent_position.x) && std::isfinite(s.agent_position.y) &&
            std::isfinite(s.agent_velocity.x) && std::isfinite(s.agent_velocity.y);
  for (const Vec2& p : s.object_positions) ok = ok && std::isfinite(p.x) && std::isfinite(p.y);
  return ok;
}

}  // namespace

void makeEnvs() {
  env(false);
  env(true);
}

int actionMessages(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  Env& e = env(in.take<std::uint8_t>() & 1);
  const int task = in.take<std::uint8_t>() % e.numTasks();
  const std::uint32_t seed = in.take<std::uint32_t>();
  e.reset(task, seed);
  while (!in.empty()) {
    const ssosil_msgs::Action msg = nextMessage(in);
    Action action;
    std::string error;
    if (!fromActionMsg(msg, action, &error)) {
      check(!error.empty(), "an unreadable message says why");
      continue;
    }
    const ssosil_msgs::Action again = toActionMsg(action, msg.observation_seq);
    Action back;
    check(fromActionMsg(again, back, nullptr) && back.type == action.type &&
              (action.type == ActionType::Discrete
                   ? back.discrete == action.discrete
                   : back.continuous.size() == action.continuous.size()),
          "an action written as a message reads back the same");
    const EnvState before = e.state();
    const ActionCheck result = e.step(action);
    const EnvState after = e.state();
    if (result == ActionCheck::Rejected)
      check(after.step == before.step, "a rejected action leaves the episode where it was");
    else
      check(after.step == before.step + 1, "an applied action advances the episode one step");
    if (result == ActionCheck::Clamped)
      check(action.type == ActionType::Continuous, "only continuous actions are clamped");
    check(finite(after), "the state stays finite");
    if (after.done) e.reset(task, seed + 1);
  }
  return 0;
}

}  // namespace fuzz
}  // namespace ssosil_sim

SSOSIL_FUZZ_ENTRY(ssosil_sim::fuzz::actionMessages)
SSOSIL_FUZZ_INIT(ssosil_sim::fuzz::makeEnvs)
