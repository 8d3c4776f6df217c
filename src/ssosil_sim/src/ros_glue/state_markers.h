#pragma once

#include <string>

#include <ssosil_msgs/EpisodeStatus.h>
#include <ssosil_msgs/PolicyStatus.h>
#include <ssosil_msgs/SimState.h>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

namespace ssosil_sim {

// Marker namespaces (rviz lists them under the MarkerArray display).
constexpr const char* MARKERS_NS_ARENA = "arena";
constexpr const char* MARKERS_NS_AGENT = "agent";
constexpr const char* MARKERS_NS_OBJECTS = "objects";
constexpr const char* MARKERS_NS_SUCCESS_RADIUS = "success_radius";
constexpr const char* MARKERS_NS_CELLS = "cells";
constexpr const char* MARKERS_NS_PADS = "pads";
constexpr const char* MARKERS_NS_INFO = "info";

// The sim's privileged state as rviz markers, in the state's frame and at its stamp.
// Pointmass: the arena's border (LINE_STRIP), the agent (SPHERE), target (id 0) and
// distractor (id 1) in their shape (CUBE or CYLINDER) and colour, and the success radius as
// a flat translucent disc on the target (CYLINDER, `success_radius` m). Pinpad (x = column,
// y = row, 1 unit per cell): the floor and wall cells (two CUBE_LISTs), the six pads (CUBE,
// ids 0-5 in pad order, their colour; a pad entered in this episode is opaque and taller) and
// the agent's cell (CUBE). Every pinpad marker is centred on z = 0, so the grid looks the
// same from above and from below (rviz's "pinpad" view looks from below, as the image does).
// Any other env is a scene: its objects (CYLINDER, grey), the current goal's success radius
// (translucent disc) and the effector (SPHERE). A state without an env gives no markers.
visualization_msgs::MarkerArray toStateMarkers(const ssosil_msgs::SimState& state,
                                               double success_radius);

// The text of the info marker: the episode (env, episode, step / limit, task, seed, running
// or done with success) and, with a policy status, the policy's state (conditioned on which
// demo, actions, sim stuck, last error). Either may be null.
std::string infoText(const ssosil_msgs::EpisodeStatus* status,
                     const ssosil_msgs::PolicyStatus* policy);

// A TEXT_VIEW_FACING marker holding `text`, placed above the scene of `env`.
visualization_msgs::Marker toInfoMarker(const std::string& env, const std::string& text,
                                        const std::string& frame_id, const ros::Time& stamp);

}  // namespace ssosil_sim
