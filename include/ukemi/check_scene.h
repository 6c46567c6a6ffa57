#pragma once
// `ukemi check` for one scenario file: loaded, its robot and names resolved, its World and
// controller built, and for a sweep its first and last runs checked as well.
#include <cstddef>
#include <string>

#include "ukemi/load_options.h"
#include "ukemi/run_options.h"
#include "ukemi/run_result.h"

namespace ukemi {

struct SceneCheck {
  /// Check()'s result (code kOk or kInvalidInput, messages with every diagnostic). When a
  /// sweep end is invalid, that run's result, its messages led by "FILE: error: run I of the
  /// sweep (KEY=VALUE, ...) is invalid:".
  RunResult result;
  size_t sweep_runs = 0;  ///< Runs of the scene's `vary` lines (0: none).
};

/// Loads `path` with `load` and checks it (Check, simulate.h); when it is valid and has `vary`
/// lines, also its sweep's first and last runs: a value that only fails with the rest of the
/// scenario (a push starting after the end) shows here, not hours into the sweep. `strict`
/// (`ukemi check --strict`): a scene with warnings is invalid input (kInvalidInput), its
/// messages ending "FILE: error: N warning(s), and --strict makes warnings errors". Never
/// throws.
SceneCheck CheckScene(const std::string& path, const LoadOptions& load, const RunOptions& run = {},
                      bool strict = false);

}  // namespace ukemi
