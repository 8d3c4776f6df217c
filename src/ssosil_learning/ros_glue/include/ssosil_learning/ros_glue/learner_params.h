#pragma once

#include <ros/node_handle.h>

#include "ssosil_learning/pipeline/learner_options.h"

namespace ssosil_learning {

// A worker node of a data-parallel learner (~options_from names the learner whose
// parameters it shares; its own ~rank says which worker it is) reads them from there.
LearnerNodeOptions loadLearnerNodeOptions(const ros::NodeHandle& pnh);

}  // namespace ssosil_learning
