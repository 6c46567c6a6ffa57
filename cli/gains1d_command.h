#pragma once
// `ukemi gains1d --mass M --v0 V --zmin Z --fmax F [--zmax Z] [--plot FILE.png]` (docs/cli.md):
// the constant PD gains (K, B) of the thesis's 1-dof analysis (§3.3.1, Eq. 3.20) for a mass hit
// at velocity V, with the K–B plane of Fig. 3.7 as a PNG on request.
#include <limits>
#include <string>

#include "engine/common/error.h"

namespace CLI {
class App;
}  // namespace CLI

namespace ukemi {

struct Gains1dOptions {
  double mass = 0, v0 = 0, z_min = 0, f_max = 0;
  double z_max = std::numeric_limits<double>::infinity();
  std::string plot;  ///< PNG path, empty: none
};

/// Adds the `gains1d` subcommand to `app`, its flags bound to `options`.
CLI::App* AddGains1dCommand(CLI::App& app, Gains1dOptions& options);

/// Solves and prints `K = ... N/m` and `B = ... N*s/m` (exit 0); no feasible gains: which
/// constraint cannot be met (exit 1); invalid options (exit 2); the plot cannot be written (3).
ExitCode Gains1dCommand(const Gains1dOptions& options);

}  // namespace ukemi
