#pragma once
// The constant PD gains of the thesis's 1-DoF impact analysis (§3.3.1, Eq. 3.20; `ukemi
// gains1d`, docs/cli.md): a mass m hit at velocity v0 stopped by a spring K and a damper B,
// keeping its position above z_min (and below z_max), its force within f_max, and critically
// damped or more (B² ≥ 4mK), with the K–B plane of Fig. 3.7 as a PNG on request.
#include <limits>
#include <string>

#include "engine/common/error.h"

namespace ukemi {

struct Gains1dProblem {
  double mass_kg = 0;  ///< m > 0
  double v0_mps = 0;   ///< Velocity just after the impact (thesis: -5 m/s).
  double z_min_m = 0;  ///< Lower joint limit, z(0) = 0 (thesis: -0.5 m).
  double f_max_N = 0;  ///< |f| ≤ f_max (thesis: 60 N).
  double z_max_m = std::numeric_limits<double>::infinity();  ///< Upper joint limit.
  std::string plot_path;  ///< The K–B plane (Fig. 3.7) as a PNG; empty: none.
};

struct Gains1dResult {
  /// kOk: feasible gains; kExpectationFailed: none (`report` says which constraint cannot be
  /// met); kInvalidInput: a bad problem; kRuntimeFailure: the solver failed or the plot could
  /// not be written (`error`).
  ExitCode code = ExitCode::kOk;
  bool feasible = false;
  double stiffness_N_per_m = 0;  ///< K
  double damping_Ns_per_m = 0;   ///< B
  /// The solution as `ukemi gains1d` prints it: K, B, the lowest position, the largest force
  /// and the damping margin with the times they occur; or "no feasible (K, B): REASON".
  std::string report;
  std::string plot_written;  ///< plot_path once written.
  std::string error;         ///< Why the code is 2 or 3 (one sentence); empty otherwise.
};

/// Validates, solves (Ipopt) and, with plot_path, draws. Never throws.
Gains1dResult SolveGains1d(const Gains1dProblem& problem);

}  // namespace ukemi
