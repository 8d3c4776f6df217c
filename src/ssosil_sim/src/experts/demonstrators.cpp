#include "ssosil_sim/demonstrator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "detail/seeded_random.h"
#include "experts/pin_pad_expert.h"
#include "experts/point_mass_expert.h"
#include "ssosil_sim/errors.h"
#include "ssosil_sim/pin_pad_layout.h"

namespace ssosil_sim {

namespace {

// A demonstrator's own generator must not share the expert's sequence: the expert's noise
// would then move in step with the demonstrator's choices.
constexpr std::uint32_t DEMONSTRATOR_SALT = 0x6d0de5a1u;

// Wraps the env's expert; reset() seeds both.
class Wrapper : public Expert {
 public:
  explicit Wrapper(std::unique_ptr<Expert> expert) : expert_(std::move(expert)) {}
  void reset(std::uint32_t seed) override {
    expert_->reset(seed);
    rng_.seed(seed ^ DEMONSTRATOR_SALT);
    started_ = false;
    onReset();
  }

 protected:
  virtual void onReset() {}
  std::unique_ptr<Expert> expert_;
  std::mt19937 rng_{0};
  bool started_ = false;  // the episode's first act() has been answered
};

// Pauses (the rest action) of 2-4 steps, starting with probability `chance` at each step.
class Hesitant : public Wrapper {
 public:
  Hesitant(std::unique_ptr<Expert> expert, Action rest, double chance)
      : Wrapper(std::move(expert)), rest_(std::move(rest)), chance_(chance) {}
  Action act(const EnvState& state) override {
    // The expert acts every step, paused or not, so its own noise does not depend on the
    // pauses; the decision to pause is drawn every step for the same reason.
    const Action action = expert_->act(state);
    const bool start = detail::uniform01(rng_) < chance_;
    const int length = 2 + detail::uniformInt(rng_, 3);
    if (pause_left_ > 0) {
      --pause_left_;
      return rest_;
    }
    if (start && state.step > 0) {
      pause_left_ = length - 1;
      return rest_;
    }
    return action;
  }

 private:
  void onReset() override { pause_left_ = 0; }
  Action rest_;
  double chance_;
  int pause_left_ = 0;
};

// ---- pointmass ----

Action clampedContinuous(double fx, double fy, double limit) {
  return Action::makeContinuous(static_cast<float>(std::clamp(fx, -limit, limit)),
                                static_cast<float>(std::clamp(fy, -limit, limit)));
}

// From the agent to the target.
struct Heading {
  double dx, dy, length;
};
Heading headingToTarget(const EnvState& state) {
  const Vec2& p = state.agent_position;
  const Vec2& target = state.object_positions[0];
  const double dx = target.x - p.x;
  const double dy = target.y - p.y;
  return {dx, dy, std::max(std::hypot(dx, dy), 1e-9)};
}

// A wrapper that steers where the state has a target (a pointmass episode); the expert acts
// every step either way, so its noise sequence is the same.
class Steering : public Wrapper {
 public:
  using Wrapper::Wrapper;
  Action act(const EnvState& state) final {
    const Action expert_action = expert_->act(state);
    if (state.object_positions.empty()) return expert_action;
    return steer(state, expert_action);
  }

 private:
  virtual Action steer(const EnvState& state, const Action& expert_action) = 0;
};

class PointMassSlow : public Wrapper {
 public:
  using Wrapper::Wrapper;
  Action act(const EnvState& state) override {
    const Action a = expert_->act(state);
    return clampedContinuous(a.continuous[0], a.continuous[1], 0.6);
  }
};

// First to a waypoint beside the straight line from the start to the target (0.3 m to a
// random side of its middle, inside the objects' range), then the expert.
class PointMassDetour : public Steering {
 public:
  using Steering::Steering;

 private:
  Action steer(const EnvState& state, const Action& expert_action) override {
    const Vec2& p = state.agent_position;
    if (!started_) {
      started_ = true;
      const Heading h = headingToTarget(state);
      const double side = detail::uniform01(rng_) < 0.5 ? -1.0 : 1.0;
      waypoint_.x = std::clamp(p.x + 0.5 * h.dx - side * 0.3 * h.dy / h.length, -0.8, 0.8);
      waypoint_.y = std::clamp(p.y + 0.5 * h.dy + side * 0.3 * h.dx / h.length, -0.8, 0.8);
      on_detour_ = true;
    }
    if (on_detour_ && std::hypot(waypoint_.x - p.x, waypoint_.y - p.y) < 0.1) on_detour_ = false;
    if (!on_detour_) return expert_action;
    // The expert's gains, toward the waypoint; no braking term, it passes through.
    return clampedContinuous(6.0 * (waypoint_.x - p.x), 6.0 * (waypoint_.y - p.y), 1.0);
  }

 private:
  Vec2 waypoint_;
  bool on_detour_ = false;
};

// Stops on the target's near edge (0.08 m short of its centre, along the line from the
// start), as a person does who stops once the agent is on the object.
class PointMassEdge : public Steering {
 public:
  using Steering::Steering;

 private:
  Action steer(const EnvState& state, const Action&) override {
    const Vec2& p = state.agent_position;
    const Vec2& target = state.object_positions[0];
    if (!started_) {
      started_ = true;
      const Heading h = headingToTarget(state);
      offset_ = {-0.08 * h.dx / h.length, -0.08 * h.dy / h.length};
    }
    const Vec2& v = state.agent_velocity;
    return clampedContinuous(6.0 * (target.x + offset_.x - p.x) - 2.5 * v.x,
                             6.0 * (target.y + offset_.y - p.y) - 2.5 * v.y, 1.0);
  }

 private:
  Vec2 offset_;
};

// The expert aiming at a point drawn uniformly within 0.07 m of the target's centre (still
// on it by the success rule, with room for the expert's noise): demos that end anywhere on
// the object, not only at its centre.
class PointMassVariedEnd : public Wrapper {
 public:
  using Wrapper::Wrapper;
  Action act(const EnvState& state) override {
    if (state.object_positions.empty()) return expert_->act(state);
    if (!started_) {
      started_ = true;
      const double r = 0.07 * std::sqrt(detail::uniform01(rng_));
      const double a = 6.283185307179586 * detail::uniform01(rng_);
      offset_ = {r * std::cos(a), r * std::sin(a)};
    }
    EnvState aimed = state;
    aimed.object_positions[0].x += offset_.x;
    aimed.object_positions[0].y += offset_.y;
    return expert_->act(aimed);
  }

 private:
  Vec2 offset_;
};

// Arrow keys: each axis is pushed with full force or not at all (released once the expert
// would push less than half), and a key changes at most every 2 steps (a person's
// reaction, not a controller's).
class PointMassKeys : public Wrapper {
 public:
  using Wrapper::Wrapper;
  Action act(const EnvState& state) override {
    const Action a = expert_->act(state);
    if (!started_ || steps_held_ >= 2) {
      started_ = true;
      steps_held_ = 0;
      for (int i = 0; i < 2; ++i) {
        const double u = a.continuous[static_cast<std::size_t>(i)];
        keys_[i] = u > 0.5 ? 1.0f : u < -0.5 ? -1.0f : 0.0f;
      }
    }
    ++steps_held_;
    return Action::makeContinuous(keys_[0], keys_[1]);
  }

 private:
  float keys_[2] = {0.0f, 0.0f};
  int steps_held_ = 0;
};

std::unique_ptr<Expert> makePointMass(const std::string& name) {
  if (name == "other_gains") {
    PointMassExpert::Gains gains;
    gains.kp = 3.0;
    gains.kd = 0.5;
    gains.noise_stddev = 0.0;
    return std::make_unique<PointMassExpert>(gains);
  }
  auto expert = makePointMassExpert();
  if (name == "slow") return std::make_unique<PointMassSlow>(std::move(expert));
  if (name == "hesitant")
    return std::make_unique<Hesitant>(std::move(expert), Action::makeContinuous(0.0f, 0.0f), 0.1);
  if (name == "detour") return std::make_unique<PointMassDetour>(std::move(expert));
  if (name == "teleop") return std::make_unique<PointMassKeys>(std::move(expert));
  if (name == "edge") return std::make_unique<PointMassEdge>(std::move(expert));
  if (name == "varied_end") return std::make_unique<PointMassVariedEnd>(std::move(expert));
  return expert;
}

// ---- pinpad ----

constexpr int MOVE_DROW[pin_pad::NUM_MOVES] = {0, -1, 1, 0, 0};
constexpr int MOVE_DCOL[pin_pad::NUM_MOVES] = {0, 0, 0, -1, 1};

// Moves only every other step: a no-op after each move.
class PinPadSlow : public Wrapper {
 public:
  using Wrapper::Wrapper;
  Action act(const EnvState& state) override {
    if (state.step % 2 == 1) return Action::makeDiscrete(pin_pad::NOOP);
    return expert_->act(state);
  }
};

// 2-5 random moves onto plain floor (never a wall or a pad: a press would change the task),
// then the expert's path from wherever they led.
class PinPadDetour : public Wrapper {
 public:
  using Wrapper::Wrapper;
  Action act(const EnvState& state) override {
    if (!started_) {
      started_ = true;
      wander_left_ = 2 + detail::uniformInt(rng_, 4);
    }
    if (wander_left_ > 0 && !state.done) {
      --wander_left_;
      const int row = static_cast<int>(std::lround(state.agent_position.y));
      const int col = static_cast<int>(std::lround(state.agent_position.x));
      int moves[pin_pad::NUM_MOVES];
      int n = 0;
      for (int m = 1; m < pin_pad::NUM_MOVES; ++m) {
        const int r = row + MOVE_DROW[m];
        const int c = col + MOVE_DCOL[m];
        if (!pin_pad::isWall(r, c) && pin_pad::padAt(r, c) < 0) moves[n++] = m;
      }
      if (n > 0) return Action::makeDiscrete(moves[detail::uniformInt(rng_, n)]);
    }
    return expert_->act(state);
  }

 private:
  int wander_left_ = 0;
};

std::unique_ptr<Expert> makePinPad(const std::string& name) {
  auto expert = makePinPadExpert();
  if (name == "slow") return std::make_unique<PinPadSlow>(std::move(expert));
  if (name == "hesitant")
    return std::make_unique<Hesitant>(std::move(expert), Action::makeDiscrete(pin_pad::NOOP), 0.2);
  if (name == "detour") return std::make_unique<PinPadDetour>(std::move(expert));
  return expert;
}

}  // namespace

std::vector<std::string> demonstratorNames(const std::string& env) {
  if (env == "pointmass")
    return {"expert", "other_gains", "slow", "hesitant", "detour", "teleop", "edge", "varied_end"};
  if (env == "pinpad") return {"expert", "slow", "hesitant", "detour"};
  return {"expert"};
}

void requireDemonstrator(const std::string& env, const std::string& name) {
  const std::vector<std::string> names = demonstratorNames(env);
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw ConfigError("no demonstrator '" + name + "' for env '" + env +
                    "' (its demonstrators: " + list + ")");
}

std::unique_ptr<Expert> makeDemonstrator(const std::string& env, const std::string& name,
                                         const std::string& scene) {
  requireDemonstrator(env, name);
  if (name == "expert") return makeExpert(env, scene);
  if (env == "pointmass") return makePointMass(name);
  return makePinPad(name);
}

}  // namespace ssosil_sim
