#pragma once
// One run of a batch (Compare, RunSweep): simulated under the batch's RunObserver, then its
// standard outputs written. Not installed.
#include <cstddef>
#include <string>

#include "ukemi/loaded_scene.h"
#include "ukemi/outputs.h"
#include "ukemi/run_observer.h"
#include "ukemi/run_result.h"

namespace ukemi {

/// Simulate(scene) as run `index` of `observer` (may be null), then WriteOutputs(result,
/// outputs) when it was simulated: their messages appended to the result's, the code made
/// kRuntimeFailure (if not worse) when the files cannot be written. `written_dir` receives the
/// folder written ("" if none). An invalid scene is returned as Simulate returns it.
RunResult SimulateAndWrite(const LoadedScene& scene, RunObserver* observer, size_t index,
                           const OutputOptions& outputs, std::string& written_dir);

}  // namespace ukemi
