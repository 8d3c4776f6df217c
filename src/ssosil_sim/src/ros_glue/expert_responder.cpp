#include "ros_glue/expert_responder.h"

#include "ros_glue/conversions.h"
#include "ssosil_sim/demonstrator.h"

namespace ssosil_sim {

std::optional<ExpertResponder::Answer> ExpertResponder::answer(const ssosil_msgs::SimState& state) {
  if (state.done) return std::nullopt;
  if (!expert_ || state.env != env_) {
    expert_ = makeDemonstrator(state.env, demonstrator_, scene_);
    env_ = state.env;
    answered_step_.reset();
  }
  if (state.episode != episode_) {
    // Seeding by the episode seed makes a whole demo a function of (task, seed).
    expert_->reset(state.seed);
    noise_.reset(state.seed);
    episode_ = state.episode;
    answered_step_.reset();
  } else if (answered_step_ && state.step <= *answered_step_) {
    ++repeated_;
    return std::nullopt;
  }
  answered_step_ = state.step;
  const Action clean = expert_->act(toEnvState(state));
  Answer answer;
  answer.label = toActionMsg(clean, state.step);
  answer.label.header.stamp = state.header.stamp;
  answer.executed = toActionMsg(noise_.perturb(clean), state.step);
  answer.executed.header.stamp = state.header.stamp;
  return answer;
}

}  // namespace ssosil_sim
