// Unit tests of ExpertResponder (no master): one answer per observation, so a state delivered
// twice neither adds a label nor moves the DART noise on.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "ros_glue/expert_responder.h"

namespace ssosil_sim {
namespace {

ssosil_msgs::SimState pointMassState(std::uint64_t episode, std::uint32_t step, bool done = false) {
  ssosil_msgs::SimState s;
  s.header.stamp = ros::Time(1.0 + 0.1 * step + 10.0 * static_cast<double>(episode));
  s.env = "pointmass";
  s.episode = episode;
  s.task_id = 0;
  s.seed = 7;
  s.step = step;
  s.done = done;
  s.agent_position.x = -0.5 + 0.05 * step;
  s.agent_position.y = 0.3;
  geometry_msgs::Point target, distractor;
  target.x = 0.6;
  target.y = -0.4;
  distractor.x = -0.6;
  distractor.y = 0.6;
  s.object_positions = {target, distractor};
  s.object_ids = {0, 6};
  return s;
}

std::vector<ExpertResponder::Answer> answersTo(ExpertResponder& responder,
                                               const std::vector<ssosil_msgs::SimState>& states) {
  std::vector<ExpertResponder::Answer> out;
  for (const auto& s : states)
    if (const auto a = responder.answer(s)) out.push_back(*a);
  return out;
}

TEST(ExpertResponder, AnswersEachObservationOnce) {
  ExpertResponder responder{DartNoise(0.0)};
  const auto first = responder.answer(pointMassState(1, 0));
  ASSERT_TRUE(first);
  EXPECT_EQ(first->label.observation_seq, 0u);
  EXPECT_EQ(first->label.header.stamp, pointMassState(1, 0).header.stamp);
  EXPECT_EQ(first->executed.continuous, first->label.continuous) << "no noise";
  EXPECT_FALSE(responder.answer(pointMassState(1, 0))) << "the same state again";
  EXPECT_EQ(responder.repeatedStates(), 1u);
  EXPECT_TRUE(responder.answer(pointMassState(1, 1)));
  EXPECT_FALSE(responder.answer(pointMassState(1, 0))) << "an older step arriving late";
  EXPECT_FALSE(responder.answer(pointMassState(1, 2, true))) << "a finished episode";
  const auto next = responder.answer(pointMassState(2, 0));
  ASSERT_TRUE(next) << "step 0 of the next episode is new";
  EXPECT_EQ(next->label.observation_seq, 0u);
  EXPECT_EQ(responder.repeatedStates(), 2u);
}

TEST(ExpertResponder, RepeatedStatesLeaveTheDartNoiseAsWithout) {
  std::vector<ssosil_msgs::SimState> clean, repeated;
  for (std::uint32_t step = 0; step < 6; ++step) {
    clean.push_back(pointMassState(1, step));
    repeated.push_back(pointMassState(1, step));
    if (step % 2 == 0) repeated.push_back(pointMassState(1, step));
  }
  ExpertResponder a{DartNoise(0.3)}, b{DartNoise(0.3)};
  const auto answers_clean = answersTo(a, clean);
  const auto answers_repeated = answersTo(b, repeated);
  ASSERT_EQ(answers_clean.size(), clean.size());
  ASSERT_EQ(answers_repeated.size(), clean.size());
  int noisy = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    EXPECT_EQ(answers_repeated[i].label.continuous, answers_clean[i].label.continuous) << i;
    EXPECT_EQ(answers_repeated[i].executed.continuous, answers_clean[i].executed.continuous) << i;
    noisy += answers_clean[i].executed.continuous != answers_clean[i].label.continuous;
  }
  EXPECT_GT(noisy, 0) << "the noise must act for this test to mean anything";
}

TEST(ExpertResponder, UnknownEnvThrows) {
  ExpertResponder responder{DartNoise(0.0)};
  ssosil_msgs::SimState s = pointMassState(1, 0);
  s.env = "no_such_env";
  EXPECT_ANY_THROW(responder.answer(s));
}

}  // namespace
}  // namespace ssosil_sim

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
