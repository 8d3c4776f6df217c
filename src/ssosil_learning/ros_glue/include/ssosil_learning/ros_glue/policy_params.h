#pragma once

#include <ros/node_handle.h>

#include "ssosil_learning/eval/evaluation.h"
#include "ssosil_learning/policy/policy_options.h"

namespace ssosil_learning {

// ~ parameters into PolicyNodeOptions (policy/policy_options.h), validated.
PolicyNodeOptions loadPolicyNodeOptions(const ros::NodeHandle& pnh);

// Parameters of evaluator_node (private namespace) into the core's EvalConfig. `seeds` and
// `checkpoint` may be comma lists ("0,1,2"); seeds may also be a YAML list or one integer.
// Relative paths are resolved against ~base_dir as for policy_node.
EvalConfig loadEvalConfig(const ros::NodeHandle& pnh);

}  // namespace ssosil_learning
