#pragma once
// `ukemi merge DIR... [--out DIR] [--metric NAME]` (docs/cli.md): the runs of one sweep from
// one or more shard folders → sweep.csv, sweep.json, junit.xml and the maps (ukemi/sweep_merge.h).
#include <string>
#include <vector>

#include "cli/command_options.h"
#include "ukemi/exit_code.h"

namespace ukemi {

ExitCode MergeCommand(const CommandOptions& options);

/// MergeSweep(dirs, out, metric, report), printing its summary (and, unless `quiet`, the files
/// written) and its errors. Also used by an unsharded `ukemi sweep` when it ends.
ExitCode MergeAndPrint(const std::vector<std::string>& dirs, const std::string& out,
                       const std::string& metric, bool quiet, bool report = false);

}  // namespace ukemi
