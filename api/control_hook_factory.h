#pragma once
// Strategy name → the controller World::Run calls: the one place the tool and the library map
// built-in strategies to controllers (controller/strategies.h names them).
#include <memory>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "engine/model/robot_model.h"
#include "engine/world/control_hook.h"

namespace ukemi {

/// The controller for `scenario.controller.strategy`, built for `model` (the robot at its
/// initial state) in the scenario's world. nullptr for "none": World::Run(nullptr) holds the
/// initial posture with the scenario's gains. `robot_dirs` are searched for the robot-side
/// file (DIR/<urdf stem>/fall_controller.txt) when none lies beside the URDF. Throws
/// InputError (at the controller statement, or in the robot file) for a controller that cannot
/// be built.
std::unique_ptr<ControlHook> MakeControlHook(const Scenario& scenario, const RobotModel& model,
                                             const std::vector<std::string>& robot_dirs);

}  // namespace ukemi
