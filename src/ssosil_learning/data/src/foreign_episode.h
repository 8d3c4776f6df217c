#pragma once

#include <rosbag/bag.h>

#include "ssosil_learning/data/bag_reader.h"

namespace ssosil_learning {
namespace detail {

// One episode of any other bag. Without episode info, actions are matched to frames by
// header stamp (an action's stamp is that of the observation it answers, as the sim and
// our nodes stamp them): the episode runs from the first frame an action answers to the
// frame after the last answered one. Frames before (a latched frame of an earlier state)
// and after are left out and counted; an answered frame after an unanswered one is an
// error (lost actions or a second episode). Without actions every frame is the demo's.
// The EpisodeStatus topic, where there is one, gives env, task, seed and success, and
// frames of a second episode are refused.
// Actions that are a robot's commands (topics.command) are paired with frames by time
// instead (see foreign_episode.cpp).
EpisodeContents readForeignEpisode(rosbag::Bag& bag, const BagTopics& topics,
                                   const EpisodeExpectation& expect, const FrameDest& dest,
                                   bool require_actions, const TopicChoice& choice);

}  // namespace detail
}  // namespace ssosil_learning
