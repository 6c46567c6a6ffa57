// The NLP of Eq. 3.20 (min K² + B² s.t. Eq. 3.17–3.19) solved with Ipopt, checked independently
// against a dense grid over the closed forms; the thesis's two cases (Fig. 3.7a: z_min = −0.5 m
// has a solution, Fig. 3.7b: z_min = −0.3 m has none).
#include "controller/gains/one_dof_nlp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "controller/gains/one_dof.h"

namespace ukemi::gains {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

GainProblem Problem(double z_min, double m = 1.0, double v0 = -5.0, double f_max = 60.0) {
  GainProblem p;
  p.mass = m;
  p.v0 = v0;
  p.z_min = z_min;
  p.f_max = f_max;
  return p;
}

struct GridBest {
  double objective = kInf, k = 0, b = 0;
  int feasible = 0;
};

/// The feasible grid node of least K² + B² in [k0, k1] × [b0, b1], step h.
GridBest BestOnGrid(const GainProblem& p, double k0, double k1, double b0, double b1, double h) {
  GridBest best;
  const int nk = static_cast<int>(std::round((k1 - k0) / h)),
            nb = static_cast<int>(std::round((b1 - b0) / h));
  for (int i = 0; i <= nk; ++i)
    for (int j = 0; j <= nb; ++j) {
      const double k = std::max(0.0, k0 + h * i), b = std::max(0.0, b0 + h * j);
      if (!IsFeasible(p, k, b)) continue;
      ++best.feasible;
      const double obj = k * k + b * b;
      if (obj < best.objective) best = {obj, k, b, best.feasible};
    }
  return best;
}

/// Checks a solution against a coarse grid over the whole feasible box, then a fine one around
/// the coarse optimum: no feasible node beats it, and the grid optimum is within resolution.
void ExpectGridAgrees(const GainProblem& p, const GainSolution& s) {
  const SearchBox box = FeasibleBox(p);
  const double coarse = box.b_max / 400.0;
  const GridBest c = BestOnGrid(p, 0.0, box.k_max, 0.0, box.b_max, coarse);
  ASSERT_GT(c.feasible, 0);
  EXPECT_GE(c.objective, s.objective - 1e-6);
  const double fine = coarse / 50.0;
  const GridBest f =
      BestOnGrid(p, c.k - 4 * coarse, c.k + 4 * coarse, c.b - 4 * coarse, c.b + 4 * coarse, fine);
  EXPECT_GE(f.objective, s.objective - 1e-6);  // Ipopt is not beaten by any feasible node
  const double slope = 2.0 * std::hypot(s.stiffness, s.damping);
  EXPECT_LE(f.objective - s.objective, slope * 10 * fine);  // and the grid gets within resolution
  EXPECT_NEAR(f.k, s.stiffness, 10 * fine);
  EXPECT_NEAR(f.b, s.damping, 10 * fine);
}

void ExpectSatisfiesEveryConstraint(const GainProblem& p, const GainSolution& s) {
  const ConstraintMargins c = EvaluateConstraints(p, s.stiffness, s.damping);
  EXPECT_GE(c.joint_lower, -1e-6);  // Eq. 3.17
  EXPECT_GE(c.joint_upper, -1e-6);
  EXPECT_GE(c.force_upper, -1e-6);  // Eq. 3.18
  EXPECT_GE(c.force_lower, -1e-6);
  EXPECT_GE(c.damping, -1e-6);  // Eq. 3.19
  EXPECT_GE(s.stiffness, 0.0);
  EXPECT_GE(s.damping, 0.0);
  // Checked directly on the closed forms too: the lowest point and the largest force.
  OneDofSystem sys;
  sys.mass = p.mass;
  sys.stiffness = s.stiffness;
  sys.damping = s.damping;
  sys.v0 = p.v0;
  sys.gravity = p.gravity;
  for (int i = 0; i <= 4000; ++i) {
    const double t = 5.0 * i / 4000.0;
    ASSERT_GE(Position(sys, t), p.z_min - 1e-6) << t;
    ASSERT_LE(std::abs(Force(sys, t)), p.f_max + 1e-6) << t;
  }
}

TEST(GainNlp, ThesisCaseHasASolution) {  // Fig. 3.7a
  const GainProblem p = Problem(-0.5);
  const GainSolution s = SolveGains(p);
  ASSERT_TRUE(s.feasible) << s.reason;
  EXPECT_GT(s.converged, 0);
  EXPECT_NEAR(s.objective, s.stiffness * s.stiffness + s.damping * s.damping, 1e-12);
  ExpectSatisfiesEveryConstraint(p, s);
  // The joint limit is what binds: K just above the static m g / |z_min| = 19.62 N/m, with the
  // damping that keeps the overshoot below z_eq within the limit.
  EXPECT_LT(s.margins.joint_lower, 1e-6);
  EXPECT_GT(s.stiffness, 9.81 / 0.5);
  ExpectGridAgrees(p, s);
}

TEST(GainNlp, ThesisCaseWithTheCloserLimitHasNoSolution) {  // Fig. 3.7b
  const GainProblem p = Problem(-0.3);
  const GainSolution s = SolveGains(p);
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.unmet, GainConstraint::kJointLimit);
  EXPECT_NE(s.reason.find("joint limit"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("Eq. 3.17"), std::string::npos) << s.reason;
  EXPECT_LT(s.best_min_position, p.z_min);
  // Independently: no node of a dense grid over the (exact) feasible box is feasible, and none
  // satisfying Eq. 3.18–3.19 gets higher than the reported best lowest point.
  const SearchBox box = FeasibleBox(p);
  EXPECT_DOUBLE_EQ(box.b_max, 12.0);
  EXPECT_DOUBLE_EQ(box.k_max, 36.0);
  const double h = 0.01;
  double best = -kInf;
  for (int i = 0; i <= 3600; ++i)
    for (int j = 0; j <= 1200; j += 1) {
      const double k = h * i, b = h * j;
      const ConstraintMargins c = EvaluateConstraints(p, k, b);
      ASSERT_LT(c.Worst(), 0.0) << "K=" << k << " B=" << b;
      if (std::min({c.force_upper, c.force_lower, c.damping}) >= -kFeasibilityTolerance)
        best = std::max(best, c.joint_lower + p.z_min);
    }
  EXPECT_LE(best, s.best_min_position + 1e-6);
  EXPECT_GE(best, s.best_min_position - 0.01);
  EXPECT_TRUE(IsFeasible(Problem(-0.45), s.best_stiffness, s.best_damping));
  // Each pair of constraints can be met; only the three together cannot: allowing oscillation
  // (dropping Eq. 3.19) both limits hold.
  ASSERT_TRUE(s.feasible_if_oscillating);
  const ConstraintMargins osc =
      EvaluateConstraints(p, s.oscillating_stiffness, s.oscillating_damping);
  EXPECT_GE(std::min({osc.joint_lower, osc.force_upper, osc.force_lower}), 0.0);
  EXPECT_LT(osc.damping, 0.0);
  EXPECT_NE(s.reason.find("allowing oscillation"), std::string::npos) << s.reason;
}

TEST(GainNlp, AnotherSystemAgreesWithTheGrid) {
  const GainProblem p = Problem(-0.4, 2.0, -3.0, 100.0);
  const GainSolution s = SolveGains(p);
  ASSERT_TRUE(s.feasible) << s.reason;
  ExpectSatisfiesEveryConstraint(p, s);
  ExpectGridAgrees(p, s);
}

TEST(GainNlp, AnUpperJointLimitIsAConstraintToo) {
  GainProblem p = Problem(-0.5, 1.0, 3.0, 60.0);  // moving up at the impact
  p.z_max = 0.2;
  const GainSolution s = SolveGains(p);
  ASSERT_TRUE(s.feasible) << s.reason;
  ExpectSatisfiesEveryConstraint(p, s);
  EXPECT_LT(std::min(s.margins.joint_upper, s.margins.joint_lower), 1e-6);
  ExpectGridAgrees(p, s);
}

TEST(GainNlp, TooHeavyAMassBlamesTheForceLimit) {
  const GainSolution s = SolveGains(Problem(-0.5, 10.0, -1.0, 60.0));  // m g = 98.1 N > 60 N
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.unmet, GainConstraint::kForceLimit);
  EXPECT_NE(s.reason.find("force limit"), std::string::npos) << s.reason;
  EXPECT_NE(s.reason.find("98.1"), std::string::npos) << s.reason;
}

TEST(GainNlp, ALimitAtOrAboveTheStartBlamesTheJointLimitAlone) {
  const GainSolution s = SolveGains(Problem(0.0));
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.unmet, GainConstraint::kJointLimit);
  EXPECT_NE(s.reason.find("for any K, B"), std::string::npos) << s.reason;
}

TEST(GainNlp, IsDeterministic) {
  const GainSolution a = SolveGains(Problem(-0.5)), b = SolveGains(Problem(-0.5));
  EXPECT_EQ(a.stiffness, b.stiffness);
  EXPECT_EQ(a.damping, b.damping);
}

TEST(GainNlp, RejectsInvalidProblems) {
  EXPECT_THROW(SolveGains(Problem(-0.5, 0.0)), std::invalid_argument);
  EXPECT_THROW(SolveGains(Problem(-0.5, -1.0)), std::invalid_argument);
  EXPECT_THROW(SolveGains(Problem(-0.5, 1.0, -5.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(SolveGains(Problem(std::nan(""))), std::invalid_argument);
  EXPECT_THROW(SolveGains(Problem(-0.5, 1.0, kInf)), std::invalid_argument);
}

TEST(GainNlp, DescribesTheConstraints) {
  EXPECT_EQ(Describe(GainConstraint::kJointLimit), "joint limit (Eq. 3.17)");
  EXPECT_EQ(Describe(GainConstraint::kForceLimit), "force limit (Eq. 3.18)");
  EXPECT_EQ(Describe(GainConstraint::kDamping), "over-damping (Eq. 3.19)");
}

}  // namespace
}  // namespace ukemi::gains
