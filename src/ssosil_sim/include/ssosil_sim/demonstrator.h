#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ssosil_sim/expert.h"

namespace ssosil_sim {

// Demonstrators other than the scripted expert: a user's demos come from their own
// controller, a teleoperator or a colleague, not from the expert the training data has. Each
// heads for the same goals as the env's expert and differs in how it moves, so that one-shot
// imitation from such demos can be measured (the demo changes, the task does not).
//
// pointmass: "expert"; "other_gains" (a softer PD: kp 3, kd 0.5, no noise); "slow" (the
//   expert's force limited to 0.6 per axis); "hesitant" (the expert, pausing with zero force
//   for 2-4 steps with probability 0.1 per step); "detour" (first to a waypoint 0.3 m to the
//   side of the straight line, then the expert); "teleop" (arrow keys: full force along each
//   axis whose expert force exceeds 0.5, a key pressed or released at most every 2 steps);
//   "edge" (stops on the target's near edge, 0.08 m short of its centre: on the target by
//   the success rule, the agent covering another part of it); "varied_end" (the expert aiming
//   at a point drawn within 0.07 m of the target's centre: demos ending anywhere on it).
// pinpad: "expert"; "slow" (a no-op after every move); "hesitant" (no-op pauses of 2-4
//   steps, starting with probability 0.2 per step);
//   "detour" (2-5 random moves onto plain floor first, then the expert's path).
// A scene env: "expert" only.
// Every demonstrator is a function of the episode seed given to reset(), like the expert.
std::vector<std::string> demonstratorNames(const std::string& env);

// Throws ConfigError naming the env's demonstrators unless `name` is one of them.
void requireDemonstrator(const std::string& env, const std::string& name);

// Throws what requireDemonstrator throws; what makeExpert throws
// for an unknown env or a bad scene file.
std::unique_ptr<Expert> makeDemonstrator(const std::string& env, const std::string& name,
                                         const std::string& scene = "");

}  // namespace ssosil_sim
