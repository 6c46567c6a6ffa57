#pragma once
// `ukemi sweep SCENE [--jobs N] [--shard K/N] [--out DIR]` (docs/cli.md): every run of the
// scene's `vary` lines, each an ordinary run into DIR/runs/<index>/, resuming after Ctrl-C.
#include "cli/command_options.h"
#include "ukemi/exit_code.h"

namespace ukemi {

ExitCode SweepCommand(const CommandOptions& options);

}  // namespace ukemi
