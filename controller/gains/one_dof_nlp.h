#pragma once
// The off-line gain tuning of the 1-dof analysis (thesis §3.3.1, Eq. 3.17–3.20): the smallest
// constant (K, B) that stop the mass of one_dof.h within its joint and force limits without
// oscillating,
//
//   min_{K,B} K² + B²                                                               (Eq. 3.20)
//   s.t.  z_min ≤ z(t) ≤ z_max   for all t ≥ 0                                      (Eq. 3.17)
//         −f_max ≤ f(t) ≤ f_max  for all t ≥ 0                                      (Eq. 3.18)
//         4 m K − B² ≤ 0                                                            (Eq. 3.19)
//         K ≥ 0, B ≥ 0
//
// The thesis evaluates Eq. 3.17 at t = t_os (Eq. 3.16) and Eq. 3.18 at t = 0 only; here both are
// the exact extrema over t ≥ 0 of the closed forms (PositionExtrema, ForceExtrema: t = 0, the
// analytic stationary times, t → ∞), which include those two. Eq. 3.19 is strict in the thesis;
// its closure B² ≥ 4 m K is used (the critically damped system does not oscillate either), so a
// minimum on the boundary is attained rather than only approached.
//
// Solved with Ipopt (interior point, limited-memory Hessian). The constraints' gradients are
// central finite differences of the extrema (step 1e-6 · max(1, |x|); one-sided at K = 0): the
// extrema are smooth in (K, B) where their time is unique (envelope theorem), so the difference
// error is ~1e-9, far below the tolerances used. Several starting points (a coarse grid's best
// feasible points and fixed fractions of the search box); the best feasible result is kept,
// feasibility being re-checked here (every constraint to kFeasibilityTolerance).
#include <string>

#include "controller/gains/one_dof.h"

namespace ukemi::gains {

/// Eq. 3.17–3.19's data. The thesis example (Eq. 3.12, Fig. 3.7a): m = 1, v0 = −5, z_min = −0.5,
/// f_max = 60; with z_min = −0.3 (Fig. 3.7b) no (K, B) exists.
struct GainProblem {
  double mass = 1.0;      ///< m > 0 [kg]
  double v0 = -5.0;       ///< ż(0) just after the impact [m/s]; z(0) = z_ref = 0
  double z_min = -0.5;    ///< lower joint limit [m] (Eq. 3.17)
  double z_max = 1e300;   ///< upper joint limit [m] (Eq. 3.17), default none
  double f_max = 60.0;    ///< force limit [N]: |f| ≤ f_max (Eq. 3.18)
  double gravity = 9.81;  ///< g ≥ 0 [m/s²]
};

/// Throws std::invalid_argument naming the bad field (m ≤ 0, f_max ≤ 0, z_min ≥ z_max, NaN...).
void ValidateGainProblem(const GainProblem& p);

/// Each constraint as a value that is ≥ 0 when it holds (its margin).
struct ConstraintMargins {
  double joint_lower = 0;  ///< min_t z − z_min [m]                     (Eq. 3.17)
  double joint_upper = 0;  ///< z_max − max_t z [m]                     (Eq. 3.17)
  double force_upper = 0;  ///< f_max − max_t f [N]                     (Eq. 3.18)
  double force_lower = 0;  ///< min_t f + f_max [N]                     (Eq. 3.18)
  double damping = 0;      ///< B² − 4 m K [N²s²/m²]                    (Eq. 3.19)
  double Worst() const;    ///< The smallest of the five (−inf if one is).
};
ConstraintMargins EvaluateConstraints(const GainProblem& p, double stiffness, double damping);

/// Absolute tolerance on every margin for a (K, B) to count as feasible.
inline constexpr double kFeasibilityTolerance = 1e-8;
bool IsFeasible(const GainProblem& p, double stiffness, double damping);

/// A box [0, k_max] × [0, b_max] containing every feasible (K, B). For v0 ≠ 0 it is exact:
/// f(0) = −B v0 (Eq. 3.15), so Eq. 3.18 needs B ≤ f_max / |v0|, and Eq. 3.19 then K ≤ B² / 4m.
/// For v0 = 0 it is a heuristic (100 times the static scales).
struct SearchBox {
  double k_max = 0, b_max = 0;
};
SearchBox FeasibleBox(const GainProblem& p);

/// The mass–spring–damper of `p` with gains K = `stiffness`, B = `damping` (Eq. 3.10).
OneDofSystem SystemOf(const GainProblem& p, double stiffness, double damping);

enum class GainConstraint { kJointLimit, kForceLimit, kDamping };
/// "joint limit (Eq. 3.17)", "force limit (Eq. 3.18)", "over-damping (Eq. 3.19)".
std::string Describe(GainConstraint c);

struct GainSolution {
  bool feasible = false;
  // Feasible: the optimum of Eq. 3.20.
  double stiffness = 0;  ///< K [N/m]
  double damping = 0;    ///< B [N·s/m]
  double objective = 0;  ///< K² + B²
  ConstraintMargins margins;
  // Infeasible: the constraint that cannot be met (given the others) and why.
  GainConstraint unmet = GainConstraint::kJointLimit;
  std::string reason;
  /// Joint limit unmet: the highest min_t z reachable under Eq. 3.18–3.19, and where.
  double best_min_position = 0, best_stiffness = 0, best_damping = 0;
  /// Joint limit unmet: whether dropping Eq. 3.19 (allowing oscillation) would let both limits
  /// hold, found on a grid over K ≤ 10 k_max, B ≤ b_max (FeasibleBox), and such a (K, B).
  bool feasible_if_oscillating = false;
  double oscillating_stiffness = 0, oscillating_damping = 0;
  // Statistics.
  int starts = 0;     ///< Ipopt runs
  int converged = 0;  ///< runs that ended Solve_Succeeded / Solved_To_Acceptable_Level
};

/// Solves Eq. 3.20. Deterministic. Throws std::invalid_argument on an invalid problem and
/// std::runtime_error if Ipopt cannot be started.
GainSolution SolveGains(const GainProblem& p);

}  // namespace ukemi::gains
