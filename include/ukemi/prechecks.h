#pragma once
// The command-line arguments that can be checked before anything runs (docs/cli.md): the
// `--snapshot` times of `ukemi run` against each scene's simulated duration and the strategy
// list of `ukemi compare`. (A sweep map's metric: CheckMapMetric, sweep_merge.h.)
#include <string>
#include <vector>

#include "ukemi/loaded_scene.h"

namespace ukemi {

/// Makes a valid `scene` invalid (its scenario dropped, an error added to its diagnostics) when
/// one of `times_s` (`--snapshot T`, as `written`; pseudo-file `--snapshot`, line N = the N-th)
/// comes after the end of its simulation, as `snapshot at T` in the file is. `written[i]` is the
/// source line of times_s[i]; a missing one is written "T s". An invalid scene is left as it is.
void CheckSnapshotTimes(LoadedScene& scene, const std::vector<double>& times_s,
                        const std::vector<std::string>& written = {});

/// The strategies of `--strategies a,b,...` (each of `written` split at its commas, in order).
/// Empty, with `error` set to the sentence to report (exit 2), when there is none, when an item
/// is empty (`a,,b`, `''`) or when one is listed twice (its runs would share one folder). The
/// names themselves are checked when each run's scene is loaded.
std::vector<std::string> ParseStrategyList(const std::vector<std::string>& written,
                                           std::string& error);

}  // namespace ukemi
