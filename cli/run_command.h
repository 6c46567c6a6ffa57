#pragma once
#include "cli/command_options.h"
#include "ukemi/exit_code.h"

namespace ukemi {

/// `ukemi run SCENE...`: simulates each scene (in parallel with --jobs), prints its table, writes
/// its outputs (one scene: --out DIR or results/<scenario>/; several: DIR/<scenario>/ each) and
/// the combined --junit file; with --plots the PNG plots of each run into its folder
/// (ukemi/plots.h). Returns the worst exit code (WorseExitCode).
ExitCode RunCommand(const CommandOptions& options);

}  // namespace ukemi
