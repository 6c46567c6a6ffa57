#pragma once
// What ukemi::Check and ukemi::Simulate return: the exit code the `ukemi` tool would give,
// the report (expectation results, metrics), the recording and the robot. Plain data.
#include <optional>
#include <string>
#include <vector>

#include "controller/robot/joint_roles.h"
#include "dsl/scenario.h"
#include "engine/common/diagnostic.h"
#include "engine/common/error.h"
#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"
#include "report/run_report.h"

namespace ukemi {

struct RunResult {
  /// kOk: every expectation held (Check: the scene is valid); kExpectationFailed;
  /// kInvalidInput (see `diagnostics`); kRuntimeFailure (the simulation diverged or the
  /// controller threw: report.failure says why); kInterrupted (RunOptions::progress said stop).
  ExitCode code = ExitCode::kOk;
  bool simulated = false;  ///< The scene was simulated: report, recording and robot are filled.
  /// Scenario, file, strategy, completion, expectation results and metrics (summary.json).
  RunReport report;
  std::vector<Diagnostic> diagnostics;  ///< Input errors and warnings (scenario, URDF, names).
  /// What the `ukemi` tool prints on stderr for this scene: formatted diagnostics and the
  /// runtime failure line, if any.
  std::string messages;
  Recording recording;                    ///< The run's time series (empty unless simulated).
  std::optional<RobotDescription> robot;  ///< The loaded robot (set once it loaded).
  std::optional<Scenario> scenario;       ///< The scenario as run (posture resolved).
  /// The robot's joints by their role in its fall-controller file (plots, the compare table's
  /// knee); empty (known() false) when the robot has none or it could not be read.
  JointRoles roles;

  bool passed() const { return code == ExitCode::kOk; }
};

}  // namespace ukemi
