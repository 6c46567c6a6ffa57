#pragma once
// The exit codes of the `ukemi` tool (docs/outputs.md) as values: ukemi::ExitCode
// (engine/common/error.h), and how the codes of several runs combine into one.
#include "engine/common/error.h"

namespace ukemi {

/// The more severe of two exit codes: interrupted (130) > invalid input (2) > runtime failure
/// (3) > expectation failed (1) > ok (0). A batch of runs ends with the worst of its codes.
ExitCode WorseExitCode(ExitCode a, ExitCode b);

}  // namespace ukemi
