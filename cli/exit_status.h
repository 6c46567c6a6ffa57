#pragma once
// How the exit codes of several scenes combine into the process's (docs/outputs.md):
// interrupted (130) > invalid input (2) > runtime failure (3) > expectation failed (1) > ok (0).
#include "engine/common/error.h"

namespace ukemi {

/// The more severe of two exit codes under the order above.
ExitCode WorseExitCode(ExitCode a, ExitCode b);

}  // namespace ukemi
