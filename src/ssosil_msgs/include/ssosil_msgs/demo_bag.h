#pragma once
// The topics of a demo bag as the recorder writes them, whatever namespace the nodes ran
// in: one definition for the recorder, the dataset reader and the tests.

namespace ssosil_msgs {
namespace demo_bag {

constexpr const char* IMAGE_TOPIC = "/image";                // sensor_msgs/Image, rgb8
constexpr const char* ACTION_TOPIC = "/action";              // ssosil_msgs/Action
constexpr const char* STATUS_TOPIC = "/status";              // ssosil_msgs/EpisodeStatus
constexpr const char* EPISODE_INFO_TOPIC = "/episode_info";  // ssosil_msgs/EpisodeInfo, last

}  // namespace demo_bag
}  // namespace ssosil_msgs
