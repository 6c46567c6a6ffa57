#pragma once
// One run of a batch (Compare, RunSweep): simulated under the batch's RunObserver, then its
// standard outputs written; and the run-folder writer they share with WriteOutputs. Not
// installed.
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "ukemi/loaded_scene.h"
#include "ukemi/outputs.h"
#include "ukemi/run_observer.h"
#include "ukemi/run_result.h"

namespace ukemi {

/// What a batch adds to a run's folder.
struct RunFolderExtras {
  /// Files (name, content) written into the folder with the run's own, before it is moved into
  /// place (a sweep's run.json); may return none.
  std::function<std::vector<std::pair<std::string, std::string>>(const RunResult&)> files;
  /// false: the caller has removed stale temporaries beside out_dir itself (a sweep does it once
  /// for runs/, instead of reading that folder before each run).
  bool remove_stale = true;
};

/// WriteOutputs with `extras`.
OutputStatus WriteRunFolder(const RunResult& result, const OutputOptions& options,
                            const RunFolderExtras& extras);

/// Simulate(scene) as run `index` of `observer` (may be null), then WriteRunOutputs(result,
/// outputs) (with `extras`) when it was simulated: a failure to write makes the run a
/// runtime failure that is not complete. `written_dir` receives the folder written ("" if
/// none). An invalid scene is returned as Simulate returns it.
RunResult SimulateAndWrite(const LoadedScene& scene, RunObserver* observer, size_t index,
                           const OutputOptions& outputs, std::string& written_dir,
                           const RunFolderExtras& extras = {});

/// What WriteRunOutputs does to a result once its outputs are written (or not).
void RecordOutputStatus(RunResult& result, const OutputStatus& written);

}  // namespace ukemi
