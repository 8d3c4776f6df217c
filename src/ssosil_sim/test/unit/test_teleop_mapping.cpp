// Teleoperation key -> action mapping: the hold window of the pointmass (terminals report
// repeats, not releases), opposite keys, and one pinpad move per key press.
#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <vector>

#include "ssosil_sim/errors.h"
#include "ssosil_sim/pin_pad_layout.h"
#include "ssosil_sim/scene_spec.h"
#include "ssosil_sim/teleop_mapping.h"

using ssosil_sim::Action;
using ssosil_sim::ActionType;
using ssosil_sim::ConfigError;
using ssosil_sim::SceneSpec;
using ssosil_sim::teleop::Key;
using ssosil_sim::teleop::KeyBindings;
using ssosil_sim::teleop::TeleopMapping;
namespace pin_pad = ssosil_sim::pin_pad;

namespace {

// The force the mapping gives at `now`.
std::pair<float, float> force(TeleopMapping& m, double now) {
  const std::optional<Action> a = m.next(now);
  EXPECT_TRUE(a);
  if (!a) return {99.f, 99.f};
  EXPECT_EQ(a->type, ActionType::Continuous);
  EXPECT_EQ(a->continuous.size(), 2u);
  return {a->continuous.at(0), a->continuous.at(1)};
}

using F = std::pair<float, float>;

}  // namespace

TEST(TeleopMapping, PointMassNoKeyIsZeroForce) {
  TeleopMapping m(ActionType::Continuous, 0.25, 1.0);
  EXPECT_EQ(force(m, 0.0), F(0.f, 0.f));
  EXPECT_EQ(force(m, 100.0), F(0.f, 0.f));
}

TEST(TeleopMapping, PointMassDirections) {
  // Up is +y and right is +x, as the top-down image shows them.
  const std::pair<Key, F> cases[] = {{Key::Up, {0.f, 1.f}},
                                     {Key::Down, {0.f, -1.f}},
                                     {Key::Left, {-1.f, 0.f}},
                                     {Key::Right, {1.f, 0.f}}};
  for (const auto& [key, expected] : cases) {
    TeleopMapping m(ActionType::Continuous, 0.25, 1.0);
    m.press(key, 10.0);
    EXPECT_EQ(force(m, 10.1), expected);
  }
}

TEST(TeleopMapping, PointMassHoldWindow) {
  TeleopMapping m(ActionType::Continuous, 0.25, 1.0);
  m.press(Key::Right, 1.0);
  EXPECT_EQ(force(m, 1.0), F(1.f, 0.f));
  EXPECT_EQ(force(m, 1.24), F(1.f, 0.f));
  EXPECT_EQ(force(m, 1.26), F(0.f, 0.f));  // released: no repeat within the window
  // Terminal repeats keep it held past the first window.
  m.press(Key::Right, 1.3);
  m.press(Key::Right, 1.5);
  EXPECT_EQ(force(m, 1.7), F(1.f, 0.f));
  EXPECT_EQ(force(m, 1.76), F(0.f, 0.f));
  // A longer window from the option.
  TeleopMapping slow(ActionType::Continuous, 2.0, 1.0);
  slow.press(Key::Up, 0.0);
  EXPECT_EQ(force(slow, 1.9), F(0.f, 1.f));
  EXPECT_EQ(force(slow, 2.1), F(0.f, 0.f));
}

TEST(TeleopMapping, PointMassOppositeKeysCancel) {
  TeleopMapping m(ActionType::Continuous, 0.25, 1.0);
  m.press(Key::Left, 0.0);
  m.press(Key::Right, 0.1);
  EXPECT_EQ(force(m, 0.2), F(0.f, 0.f));
  // Once left's window is over, right alone pushes.
  EXPECT_EQ(force(m, 0.3), F(1.f, 0.f));
  m.press(Key::Up, 1.0);
  m.press(Key::Down, 1.0);
  EXPECT_EQ(force(m, 1.1), F(0.f, 0.f));
}

TEST(TeleopMapping, PointMassDiagonalAndForceMagnitude) {
  TeleopMapping m(ActionType::Continuous, 0.25, 0.5);
  m.press(Key::Up, 0.0);
  m.press(Key::Left, 0.0);
  EXPECT_EQ(force(m, 0.1), F(-0.5f, 0.5f));
}

TEST(TeleopMapping, PointMassSpaceLetsGoAndClearForgets) {
  TeleopMapping m(ActionType::Continuous, 10.0, 1.0);
  m.press(Key::Right, 0.0);
  m.press(Key::Up, 0.0);
  m.press(Key::Space, 0.1);
  EXPECT_EQ(force(m, 0.2), F(0.f, 0.f));
  m.press(Key::Down, 0.3);
  m.clear();
  EXPECT_EQ(force(m, 0.4), F(0.f, 0.f));
  EXPECT_EQ(m.queuedMoves(), 0u);  // pointmass never queues
}

TEST(TeleopMapping, PinPadOneActionPerKeyPress) {
  TeleopMapping m(ActionType::Discrete, 0.25, 1.0);
  EXPECT_FALSE(m.next(0.0)) << "no key, no move";
  for (Key k : {Key::Right, Key::Right, Key::Up, Key::Space, Key::Left, Key::Down})
    EXPECT_TRUE(m.press(k, 0.0));
  EXPECT_EQ(m.queuedMoves(), 6u);
  for (int expected :
       {pin_pad::RIGHT, pin_pad::RIGHT, pin_pad::UP, pin_pad::NOOP, pin_pad::LEFT, pin_pad::DOWN}) {
    const std::optional<Action> a = m.next(100.0);  // no hold window: time does not matter
    ASSERT_TRUE(a);
    EXPECT_EQ(a->type, ActionType::Discrete);
    EXPECT_EQ(a->discrete, expected);
  }
  EXPECT_FALSE(m.next(100.0)) << "each press is taken once";
}

TEST(TeleopMapping, PinPadMoveIndices) {
  // The Action message's convention: 0 no-op, 1 up (row-1), 2 down, 3 left (col-1), 4 right.
  // Bindings order: up, down, left, right, space.
  EXPECT_EQ(KeyBindings::pinPad().moves, (std::array<int, 5>{1, 2, 3, 4, 0}));
}

// The reacher's default keys: right/left turn the shoulder (action 0), up/down the elbow.
TEST(TeleopMapping, SceneKeysDriveTheActionsTheFileNames) {
  SceneSpec spec;
  spec.actuators = {"shoulder", "elbow", "wrist"};
  spec.teleop_push = {std::vector<double>{0, 0, 1}, {0, 0, -1}, {-1, 0, 0}, {1, 0, 0}};
  TeleopMapping m(KeyBindings::scene(spec), 0.25, 0.5);
  m.press(Key::Up, 10.0);
  m.press(Key::Right, 10.0);
  auto a = m.next(10.1);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->continuous, (std::vector<float>{0.5f, 0.0f, 0.5f}));
  a = m.next(10.5);  // both released
  EXPECT_EQ(a->continuous, (std::vector<float>{0.0f, 0.0f, 0.0f}));

  SceneSpec discrete;
  discrete.actuators = {"a"};
  discrete.moves = {{0.0}, {1.0}};
  discrete.move_names = {"stay", "go"};
  discrete.teleop_moves = {1, -1, -1, -1, 0};
  TeleopMapping d(KeyBindings::scene(discrete), 0.25, 1.0);
  d.press(Key::Down, 1.0);  // unbound: no move
  d.press(Key::Up, 1.0);
  d.press(Key::Space, 1.0);
  EXPECT_EQ(d.next(1.0)->discrete, 1);
  EXPECT_EQ(d.next(1.0)->discrete, 0);
  EXPECT_FALSE(d.next(1.0));
  EXPECT_FALSE(KeyBindings::scene(SceneSpec()).any());
}

TEST(TeleopMapping, ResetAndQuitAreNoMoves) {
  TeleopMapping pinpad(ActionType::Discrete);
  EXPECT_TRUE(pinpad.press(Key::Reset, 0.0));
  EXPECT_TRUE(pinpad.press(Key::Quit, 0.0));
  EXPECT_EQ(pinpad.queuedMoves(), 0u);
  TeleopMapping pointmass(ActionType::Continuous);
  pointmass.press(Key::Reset, 0.0);
  pointmass.press(Key::Quit, 0.0);
  EXPECT_EQ(force(pointmass, 0.1), F(0.f, 0.f));
}

TEST(TeleopMapping, PinPadQueueIsBoundedAndClearEmptiesIt) {
  TeleopMapping m(ActionType::Discrete);
  for (std::size_t i = 0; i < TeleopMapping::MAX_QUEUED_MOVES; ++i)
    ASSERT_TRUE(m.press(Key::Up, 0.0));
  EXPECT_FALSE(m.press(Key::Up, 0.0));
  EXPECT_EQ(m.queuedMoves(), TeleopMapping::MAX_QUEUED_MOVES);
  m.clear();
  EXPECT_EQ(m.queuedMoves(), 0u);
  EXPECT_FALSE(m.next(0.0));
}

TEST(TeleopMapping, BadOptionsAreRefused) {
  EXPECT_THROW(TeleopMapping(ActionType::Continuous, 0.0, 1.0), ConfigError);
  EXPECT_THROW(TeleopMapping(ActionType::Continuous, -1.0, 1.0), ConfigError);
  EXPECT_THROW(TeleopMapping(ActionType::Continuous, 0.25, 0.0), ConfigError);
  EXPECT_THROW(TeleopMapping(ActionType::Continuous, 0.25, 1.5), ConfigError);
  EXPECT_NO_THROW(TeleopMapping(ActionType::Continuous, 0.25, 1.0));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
