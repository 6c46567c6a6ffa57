#pragma once
// `ukemi merge DIR... [--out DIR] [--metric NAME]` (docs/cli.md): the runs of one sweep from
// one or more shard folders → sweep.csv, sweep.json, junit.xml and the maps.
#include <string>
#include <vector>

#include "cli/command_options.h"
#include "engine/common/error.h"

namespace ukemi {

ExitCode MergeCommand(const CommandOptions& options);

/// Merges the runs found in `dirs` into `out`, printing a summary (and, unless `quiet`, the
/// files written). Also used by an unsharded `ukemi sweep` when it ends.
ExitCode MergeSweep(const std::vector<std::string>& dirs, const std::string& out,
                    const std::string& metric, bool quiet);

}  // namespace ukemi
