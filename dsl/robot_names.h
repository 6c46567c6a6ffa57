#pragma once
// Checks the names a scenario uses (bodies, joints, frames) against a robot, with did-you-mean
// hints. ResolveScenario calls it after LoadUrdf; tests call it with a robot built by hand.
#include "dsl/scenario.h"
#include "engine/common/diagnostic.h"
#include "engine/robot/robot_description.h"

namespace ukemi {

/// Reports every name of scenario.robot_names that `robot` does not have. True if all resolve.
bool CheckRobotNames(const Scenario& scenario, const RobotDescription& robot,
                     DiagnosticList& diags);

}  // namespace ukemi
