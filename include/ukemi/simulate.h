#pragma once
// Running a loaded scene: the same code path as `ukemi check` and `ukemi run`. Neither
// function throws for bad input or a failed simulation: the result carries the exit code,
// the diagnostics and the failure. Safe to call from several threads at once on different
// scenes (each call builds its own World); see docs/library.md for the threading rules.
#include "ukemi/loaded_scene.h"
#include "ukemi/run_options.h"
#include "ukemi/run_result.h"

namespace ukemi {

/// Loads the robot and posture, resolves every body, joint and frame name and the controller
/// (built-in strategy, `external NAME` or options.hook), and builds the World, without
/// simulating. code is kOk or kInvalidInput.
RunResult Check(const LoadedScene& scene, const RunOptions& options = {});

/// Check, then simulates the scene with its controller, evaluates its expectations and
/// computes the metrics. Writes nothing: see WriteOutputs (outputs.h).
RunResult Simulate(const LoadedScene& scene, const RunOptions& options = {});

}  // namespace ukemi
