#pragma once
// `ukemi robot init ROBOT.urdf [--srdf FILE] [--repair inertia] [--out DIR] [--force]`
// (docs/cli.md, docs/robots.md "Bring your own robot"): drafts a robot's fall_controller.txt,
// standing posture, servo gains and scenes from its URDF.
#include "ukemi/exit_code.h"
#include "ukemi/robot_init.h"

namespace CLI {
class App;
}  // namespace CLI

namespace ukemi {

/// Adds `robot` and its `init` subcommand to `app`, the flags bound to `options`; returns `init`.
CLI::App* AddRobotInitCommand(CLI::App& app, RobotInitOptions& options);

/// InitRobot (ukemi/robot_init.h): prints each note, then each file written (exit 0); the
/// robot refused or a file in the way (2, with the reason); a file not written (3).
ExitCode RobotInitCommand(RobotInitOptions options);

}  // namespace ukemi
