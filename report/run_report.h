#pragma once
// Everything the reports say about one scenario run: identification, how the run ended, the
// expectation results and the metrics. Filled by the runner (cli/), read by every writer.
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"
#include "engine/world/world_spec.h"
#include "expect/expectation_result.h"
#include "expect/metrics.h"

namespace ukemi {

/// What the run's robot was made of that the published files did not say directly: where each
/// joint's armature came from, and the inertias `repair inertia` changed (summary.json "robot").
struct RobotReport {
  struct JointArmature {
    std::string joint;
    double armature = 0;  ///< As simulated [kg·m² or kg].
    std::string source;   ///< The file, "scenario" (a `joint ... armature` line), "" for none.
  };
  std::vector<JointArmature> armature;  ///< Every movable joint, in body order.
  std::vector<InertiaRepair> inertia_repairs;

  std::vector<std::string> JointsWithoutArmature() const;
  /// One line: "armature: 30 of 30 joints from talos.srdf <rotor_params>" or, with several
  /// sources, each with its count; then "none for N: J1, J2, ..." (docs/outputs.md).
  std::string ArmatureLine() const;
};

/// The robot section of `robot` as `spec` (its `joint ... armature` lines) runs it.
RobotReport MakeRobotReport(const RobotDescription& robot, const RobotSpec& spec);

struct RunReport {
  std::string scenario;  ///< Scenario name.
  std::string file;      ///< Scenario file as given on the command line.
  std::string strategy;  ///< Controller strategy the run used.
  bool complete = false;  ///< The simulation reached its duration.
  std::string failure;    ///< Why not (runtime failure, interruption); empty when complete.
  /// Formatted diagnostics when the scenario could not be run at all (invalid input).
  std::string input_error;
  double sim_time_s = 0;   ///< Simulated time reached [s].
  double wall_time_s = 0;  ///< Wall-clock time of the simulation [s].
  std::vector<ExpectationResult> expectations;
  Metrics metrics;
  /// One-line notes on how the run was modelled (a robot without rotor_inertia.txt, armature a
  /// system Simbody cannot model, ...): printed with the console summary.
  std::vector<std::string> notes;
  /// What the controller logged (fall detected, impact, QP failures), in time order.
  struct ControllerEvent {
    double time_s = 0;
    std::string what;
  };
  std::vector<ControllerEvent> controller_events;
  RobotReport robot;  ///< Empty when the robot did not load.

  /// The run completed, its input was valid and every expectation held.
  bool passed() const;
};

}  // namespace ukemi
