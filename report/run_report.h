#pragma once
// Everything the reports say about one scenario run: identification, how the run ended, the
// expectation results and the metrics. Filled by the runner (cli/), read by every writer.
#include <string>
#include <vector>

#include "expect/expectation_result.h"
#include "expect/metrics.h"

namespace ukemi {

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

  /// The run completed, its input was valid and every expectation held.
  bool passed() const;
};

}  // namespace ukemi
