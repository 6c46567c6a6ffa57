#pragma once
#include "cli/command_options.h"
#include "ukemi/exit_code.h"

namespace ukemi {

/// `ukemi check SCENE...`: parses each scene, loads its robot, resolves every name and builds
/// the world without simulating. kOk, or kInvalidInput with every diagnostic on stderr.
ExitCode CheckCommand(const CommandOptions& options);

}  // namespace ukemi
