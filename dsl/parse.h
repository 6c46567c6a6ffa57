#pragma once
// Entry points of the scenario language: text → checked Scenario, with every error of a file
// reported at once (file:line:col, source line, caret, hint).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dsl/scenario.h"
#include "engine/common/diagnostic.h"
#include "engine/robot/robot_description.h"

namespace ukemi {

struct ParseOptions {
  /// `--set KEY=VALUE` overrides, applied after the whole file (and its includes) is read.
  std::vector<std::pair<std::string, std::string>> overrides;
  /// `--strategy S`: replaces the controller strategy (checked like the statement).
  std::optional<std::string> strategy;
  /// Folders searched, in order, for a relative robot URDF or include path that is not found
  /// relative to the scenario file (the repo's robots/, then ../shared/robots/).
  std::vector<std::string> search_dirs;
  /// `--vary 'KEY from A to B step S'`: more `vary` lines, after the file's (pseudo-file
  /// `--vary`, line N = the N-th).
  std::vector<std::string> variations;
  /// A scenario whose `vary` lines make more runs than this is an error (`--max-runs`).
  std::uint64_t max_runs = 1000000;
};

/// Reads, parses and checks a scenario file (and its includes). Syntax, units, ranges and
/// timeline checks only: robot names are checked by ResolveScenario. Returns nullopt when any
/// error was reported into `diags`.
std::optional<Scenario> ParseScenarioFile(const std::string& path, const ParseOptions& options,
                                          DiagnosticList& diags);

/// The same from text in memory (`file` is the name used in diagnostics; includes are resolved
/// relative to its folder). Used by tests and the fuzzer.
std::optional<Scenario> ParseScenarioText(const std::string& text, const std::string& file,
                                          const ParseOptions& options, DiagnosticList& diags);

/// Loads the scenario's robot (LoadUrdf) and posture (LoadPosture) and checks every name the
/// scenario uses (bodies, joints, frames) with did-you-mean hints. Fills the posture into
/// scenario.world.robot.posture. Returns the robot, or nullopt after reporting errors.
std::optional<RobotDescription> ResolveScenario(Scenario& scenario, DiagnosticList& diags);

}  // namespace ukemi
