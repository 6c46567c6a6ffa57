#pragma once
// QP fixtures shared by the tests and the benchmark: random feasible problems of given shapes
// (fixed seeds) and the hand-made degenerate, infeasible and invalid cases.
#include <cstdint>
#include <string>
#include <vector>

#include "controller/qp/qp.h"

namespace ukemi::qp::testing {

struct RandomShape {
  int n = 90, m_eq = 20, m_in = 62;
  bool bounds = true;
  bool two_sided = true;  ///< Rows with both sides finite (else one side each, alternating).
  /// Scale of g and the range of the distances of the sides to the feasible point: the defaults
  /// make a stress test where ~65 of 62 + 90 inequalities end active (a near vertex); the
  /// controller's problems are closer to Typical().
  double gradient_scale = 3, side_min = 0.05, side_max = 1.5;
  /// When > 0: g = −H x_c with the unconstrained minimum x_c this far (per coordinate, Gaussian)
  /// from the feasible point, instead of g = gradient_scale × Gaussian.
  double center_offset = 0;
  /// ~10–20 active inequalities (the controller's problems: a few friction cones and limits).
  static RandomShape Typical() { return {90, 20, 62, true, true, 0, 0.3, 3.0, 0.12}; }
};

/// A feasible, strictly convex problem: H = BᵀB/n + 0.05 I, constraints around a random
/// feasible point, a gradient large enough that a good part of the inequalities are active.
QpProblem RandomProblem(const RandomShape& shape, uint64_t seed);

/// `base` with g and the constraint sides moved by `step` × a fixed random direction (a slowly
/// varying sequence for warm starts: use step = k × 1e-3); with `change_h`, H as well (by
/// step × a fixed symmetric direction of norm ~1, H stays positive definite for small steps),
/// as in the whole-body QP whose H follows the robot's configuration.
QpProblem Perturbed(const QpProblem& base, double step, uint64_t seed, bool change_h = false);

struct Fixture {
  std::string name;
  QpProblem problem;
  QpStatus expected;
};

/// All built-in fixtures (names are valid gtest parameter names).
std::vector<Fixture> BuiltinFixtures();

}  // namespace ukemi::qp::testing
