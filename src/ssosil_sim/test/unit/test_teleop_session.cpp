// The teleop session's rules: keys, which statuses count, and one answer per observation
// only after the first movement key.
#include <gtest/gtest.h>

#include "ssosil_sim/errors.h"
#include "ssosil_sim/scene_spec.h"
#include "ssosil_sim/teleop_session.h"

namespace ssosil_sim {
namespace teleop {
namespace {

using KR = TeleopSession::KeyResult;
using SR = TeleopSession::StatusResult;

TEST(TeleopSession, AnObservationIsAnsweredOnceAndOnlyAfterAMovementKey) {
  TeleopSession s(TeleopMapping(KeyBindings::pointMass(), 0.25, 1.0));
  s.startEpisode(7);
  EXPECT_EQ(s.observe({7, 0, false, 1000}), SR::ONGOING);
  EXPECT_FALSE(s.next(0.0));  // the sim waits for the first key
  EXPECT_EQ(s.press(Key::Right, 0.0), KR::TAKEN);
  const auto a = s.next(0.1);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->step, 0u);
  EXPECT_EQ(a->stamp_ns, 1000u);  // the observation's own stamp
  EXPECT_FLOAT_EQ(a->action.continuous[0], 1.0f);
  EXPECT_FALSE(s.next(0.1));  // answered already
  EXPECT_EQ(s.observe({7, 1, false, 2000}), SR::ONGOING);
  const auto b = s.next(1.0);  // the key is no longer held: zero force, still one answer
  ASSERT_TRUE(b);
  EXPECT_EQ(b->step, 1u);
  EXPECT_FLOAT_EQ(b->action.continuous[0], 0.0f);
}

TEST(TeleopSession, OtherEpisodesAndTheEndAreTold) {
  TeleopSession s(TeleopMapping(KeyBindings::pointMass(), 0.25, 1.0));
  s.startEpisode(2);
  EXPECT_EQ(s.observe({1, 5, false, 1}), SR::OTHER_EPISODE);  // an earlier one
  EXPECT_EQ(s.press(Key::Up, 0.0), KR::TAKEN);
  EXPECT_EQ(s.observe({2, 3, true, 9}), SR::ENDED);
  EXPECT_EQ(s.observe({2, 3, true, 9}), SR::ALREADY_ENDED);  // a repeated last status
  EXPECT_TRUE(s.over());
  EXPECT_FALSE(s.next(0.0));  // nothing answers a finished episode
  EXPECT_EQ(s.press(Key::Up, 0.0), KR::OVER);
  EXPECT_EQ(s.press(Key::Reset, 0.0), KR::NEW_EPISODE);
  EXPECT_EQ(s.press(Key::Quit, 0.0), KR::QUIT);
  s.startEpisode(3);  // a new episode forgets the end and the keys
  EXPECT_FALSE(s.over());
  EXPECT_EQ(s.observe({3, 0, false, 10}), SR::ONGOING);
  EXPECT_FALSE(s.next(0.0));
}

TEST(TeleopSession, PinpadMovesWaitForObservationsAndAFullQueueDrops) {
  TeleopSession s(TeleopMapping(KeyBindings::pinPad(), 0.25, 1.0));
  EXPECT_TRUE(s.discrete());
  s.startEpisode(1);
  EXPECT_EQ(s.press(Key::Up, 0.0), KR::TAKEN);
  EXPECT_EQ(s.press(Key::Left, 0.0), KR::TAKEN);
  EXPECT_FALSE(s.next(0.0));  // no observation yet: the moves wait
  EXPECT_EQ(s.observe({1, 0, false, 5}), SR::ONGOING);
  ASSERT_TRUE(s.next(0.0));
  EXPECT_EQ(s.queuedMoves(), 1u);
  EXPECT_FALSE(s.next(0.0));  // one move per observation
  EXPECT_EQ(s.observe({1, 1, false, 6}), SR::ONGOING);
  ASSERT_TRUE(s.next(0.0));
  EXPECT_FALSE(s.next(0.0));
  for (std::size_t i = 0; i < TeleopMapping::MAX_QUEUED_MOVES; ++i) s.press(Key::Down, 0.0);
  EXPECT_EQ(s.press(Key::Down, 0.0), KR::DROPPED);
  EXPECT_NE(s.helpLine("pinpad").find("one cell"), std::string::npos);
}

TEST(TeleopSession, ASceneFileWithoutKeysIsRefusedNamingIt) {
  SceneSpec spec;
  spec.path = "/tmp/my_scene.yaml";
  try {
    KeyBindings::forEnv("scene", spec);
    FAIL() << "a scene without teleop keys was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/my_scene.yaml: no teleop keys"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(KeyBindings::forEnv("pinpad", spec).type, ActionType::Discrete);
  EXPECT_EQ(KeyBindings::forEnv("pointmass", spec).type, ActionType::Continuous);
}

}  // namespace
}  // namespace teleop
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
