#pragma once
// `ukemi gains1d --mass M --v0 V --zmin Z --fmax F [--zmax Z] [--plot FILE.png]` (docs/cli.md):
// the constant PD gains (K, B) of the thesis's 1-dof analysis (§3.3.1, Eq. 3.20) for a mass hit
// at velocity V, with the K–B plane of Fig. 3.7 as a PNG on request.
#include "ukemi/exit_code.h"
#include "ukemi/gains1d.h"

namespace CLI {
class App;
}  // namespace CLI

namespace ukemi {

/// Adds the `gains1d` subcommand to `app`, its flags bound to `problem`'s fields.
CLI::App* AddGains1dCommand(CLI::App& app, Gains1dProblem& problem);

/// SolveGains1d (ukemi/gains1d.h), printing `K = ... N/m` and `B = ... N*s/m` (exit 0); no
/// feasible gains: which constraint cannot be met (exit 1); invalid options (exit 2); the
/// solver failed or the plot cannot be written (3).
ExitCode Gains1dCommand(const Gains1dProblem& problem);

}  // namespace ukemi
