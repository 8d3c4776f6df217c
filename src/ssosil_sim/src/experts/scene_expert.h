#pragma once

#include <memory>

#include "ssosil_sim/expert.h"
#include "ssosil_sim/scene_spec.h"

namespace ssosil_sim {

// The generic expert of scene tasks: operational-space PD on the effector toward the current
// goal (EnvState::goal_position), F = kp * error - kd * effector velocity, turned into joint
// torques by damped least squares through the effector's Jacobian (so a badly conditioned
// arm still moves sensibly) and into actions along each actuator's transmission. It reads
// the arm from EnvState's joint state with its own kinematic copy of the scene's model.
// Discrete scenes: the move closest to that command. Gains and noise from the file's
// `expert`. Throws ConfigError as SceneEnv does for the model.
std::unique_ptr<Expert> makeSceneExpert(const SceneSpec& spec);

}  // namespace ssosil_sim
