#pragma once
// Strategy name → the controller World::Run calls. The one place the tool maps strategies to
// controllers; it moves to controller/ once the gain strategies exist there.
#include <memory>

#include "dsl/scenario.h"
#include "engine/model/robot_model.h"
#include "engine/world/control_hook.h"

namespace ukemi {

/// The controller for `spec.strategy`, built for `model` (the robot at its initial state).
/// nullptr for "none" and "stiff": World::Run(nullptr) holds the initial posture with the
/// scenario's (default stiff) gains. Throws InputError at spec.where for a strategy this build
/// knows by name but cannot run.
std::unique_ptr<ControlHook> MakeControlHook(const ControllerSpec& spec, const RobotModel& model);

}  // namespace ukemi
