#pragma once
#include "cli/command_options.h"
#include "ukemi/exit_code.h"

namespace ukemi {

/// `ukemi compare SCENE --strategies a,b,...`: runs the scene once per strategy, writes each
/// run's outputs to DIR/<strategy>/ and DIR/compare.json (DIR: --out or results/<scenario>/),
/// prints one table with a column per strategy (FormatStrategyTable); with --plots also each
/// run's plots into DIR/<strategy>/ and the overlays into DIR (plot/run_plots.h). Returns
/// the worst exit code of the runs (3 when compare.json or a plot cannot be written).
ExitCode CompareCommand(const CommandOptions& options);

}  // namespace ukemi
