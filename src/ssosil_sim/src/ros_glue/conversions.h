#pragma once

#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <ssosil_msgs/Action.h>
#include <ssosil_msgs/CollectionSummary.h>
#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/SimState.h>

#include "ssosil_sim/collection.h"
#include "ssosil_sim/sim_session.h"
#include "ssosil_sim/types.h"

namespace ssosil_sim {

// Core image -> rgb8 sensor_msgs/Image (copies the pixels; keeps msg.header). Throws
// std::invalid_argument when the pixels do not fill width x height.
void toImageMsg(const Image& image, sensor_msgs::Image& msg);

// A pinhole camera_info matching the image size; the fixed top-down camera has no
// distortion. `fovy_deg` is the vertical field of view.
sensor_msgs::CameraInfo makeCameraInfo(int width, int height, double fovy_deg);

// ssosil_msgs/Action -> core action. Returns false (with a reason) if the message type
// field is not one of the known types; dimension and value checks are the env's job.
bool fromActionMsg(const ssosil_msgs::Action& msg, Action& action, std::string* error);
ssosil_msgs::Action toActionMsg(const Action& action, std::uint32_t observation_seq);

void toSimStateMsg(const EnvState& state, const std::string& env, std::uint64_t episode,
                   ssosil_msgs::SimState& msg);

// ssosil_msgs/SimState -> core state (what experts act on).
EnvState toEnvState(const ssosil_msgs::SimState& msg);

// world -> agent; pinpad cells are mapped to metres-like units (1 cell = 1 unit).
geometry_msgs::TransformStamped toAgentTransform(const EnvState& state,
                                                 const std::string& world_frame,
                                                 const std::string& agent_frame);

ssosil_msgs::EpisodeStatus toStatusMsg(const SimStatus& status);

// What a collection worker did; `seconds`: its wall time.
ssosil_msgs::CollectionSummary toSummaryMsg(const CollectionTally& tally,
                                            const CollectionPlan& plan, int worker, int workers,
                                            double seconds);

}  // namespace ssosil_sim
