#pragma once
// `ukemi robot init ROBOT.urdf` (docs/robots.md "Bring your own robot"): drafts everything a
// robot needs to be simulated falling, from its URDF (and SRDF) alone: the fall controller's
// robot file, a standing posture, servo gains derived from the robot, and scenes that run.
#include <string>
#include <vector>

#include "ukemi/exit_code.h"

namespace ukemi {

struct RobotInitOptions {
  std::string urdf;  ///< The robot's URDF, as published.
  /// The SRDF whose <rotor_params> give the armature; "": the one beside the URDF whose robot
  /// name matches, if any (as a scene finds it).
  std::string srdf;
  bool repair_inertia = false;  ///< `repair inertia` (docs/robots.md).
  std::string out_dir;          ///< Where to write; "": the URDF's folder.
  bool force = false;           ///< Replace files that exist (otherwise nothing is written).
  /// Folders a scene's paths are also resolved against (StandardRobotDirs()): a URDF found in
  /// one of them is written by that shorter path when the relative one would climb out.
  std::vector<std::string> search_dirs;
  /// The control period the gains are bounded for [s] (the controller's default).
  double period_s = 0.005;
};

struct RobotInitResult {
  /// kOk: every file written; kInvalidInput: the robot is refused (`error` says why, with
  /// file:line:col where there is one) or a file exists; kRuntimeFailure: a file could not be
  /// written (none is left).
  ExitCode code = ExitCode::kOk;
  std::vector<std::string> files;  ///< Written, in order.
  /// Each guess the drafts made and what they could not decide, for the user to read.
  std::vector<std::string> notes;
  std::string error;
};

/// Loads the robot, drafts the files and writes them: fall_controller.txt, standing.txt,
/// robot.fall (the robot line, the gains, the armature an explicit SRDF gives), and the scenes
/// stand.fall, front_fall.fall, back_fall.fall and side_fall.fall. Never throws.
RobotInitResult InitRobot(const RobotInitOptions& options);

}  // namespace ukemi
