#pragma once

#include <ssosil_msgs/PolicyStatus.h>

#include "ssosil_learning/policy/policy_session.h"

namespace ssosil_learning {

// policy/status from the session's status (stamp and command fields are the caller's).
ssosil_msgs::PolicyStatus toPolicyStatusMsg(const PolicySessionStatus& status);

}  // namespace ssosil_learning
