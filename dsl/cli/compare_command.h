#pragma once
#include "dsl/cli/command_options.h"
#include "engine/common/error.h"

namespace ukemi {

/// `ukemi compare SCENE --strategies a,b,...`: runs the scene once per strategy, writes each
/// run's outputs to DIR/<strategy>/ and DIR/compare.json (DIR: --out or results/<scenario>/),
/// prints one table with a column per strategy. Returns the worst exit code of the runs.
ExitCode CompareCommand(const CommandOptions& options);

}  // namespace ukemi
