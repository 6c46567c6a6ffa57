// The closed forms of the 1-dof analysis (thesis §3.3.1, Eq. 3.10–3.16) against an RK4
// integration of Eq. 3.10 in the three damping regimes and at the critical boundary, and against
// the thesis's printed formulas for its numbers (Eq. 3.12).
#include "controller/gains/one_dof.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace ukemi::gains {
namespace {

struct State {
  double z, v;
};

/// ż = v, m v̇ = −K z − B v − m g (Eq. 3.10 with z_ref = ż_ref = 0).
State Derivative(const OneDofSystem& s, const State& x) {
  return {x.v, (-s.stiffness * x.z - s.damping * x.v) / s.mass - s.gravity};
}

/// Classical RK4 from (0, v0) to each of `times` (increasing) with step ≤ h.
std::vector<State> IntegrateRk4(const OneDofSystem& s, const std::vector<double>& times,
                                double h = 1e-4) {
  std::vector<State> out;
  State x{0.0, s.v0};
  double t = 0.0;
  for (double target : times) {
    while (t < target) {
      const double dt = std::min(h, target - t);
      const State k1 = Derivative(s, x);
      const State k2 = Derivative(s, {x.z + 0.5 * dt * k1.z, x.v + 0.5 * dt * k1.v});
      const State k3 = Derivative(s, {x.z + 0.5 * dt * k2.z, x.v + 0.5 * dt * k2.v});
      const State k4 = Derivative(s, {x.z + dt * k3.z, x.v + dt * k3.v});
      x.z += dt / 6.0 * (k1.z + 2.0 * k2.z + 2.0 * k3.z + k4.z);
      x.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
      t = target - t <= h ? target : t + dt;
    }
    out.push_back(x);
  }
  return out;
}

OneDofSystem System(double k, double b, double m = 1.0, double v0 = -5.0) {
  OneDofSystem s;
  s.mass = m;
  s.stiffness = k;
  s.damping = b;
  s.v0 = v0;
  return s;
}

std::string Name(const OneDofSystem& s) {
  return "m=" + std::to_string(s.mass) + " K=" + std::to_string(s.stiffness) +
         " B=" + std::to_string(s.damping) + " v0=" + std::to_string(s.v0);
}

/// Systems covering the regimes: over, critical (exact and ±1e-7 in B), under, undamped,
/// spring-less, a heavier mass moving up.
std::vector<OneDofSystem> Cases() {
  return {System(20, 12),
          System(10, 10),
          System(1, 30),
          System(25, 10),
          System(25, 10 + 1e-7),
          System(25, 10 - 1e-7),
          System(36, 12),
          System(50, 4),
          System(30, 0),
          System(0, 5),
          System(0, 0),
          System(8, 3, 2.0, 3.0),
          System(200, 40, 2.0, 3.0),
          System(32, 16, 2.0, -1.0)};
}

TEST(OneDof, RegimesFollowTheSignOfGamma) {
  EXPECT_EQ(Regime(System(20, 12)), DampingRegime::kOverDamped);
  EXPECT_EQ(Regime(System(25, 10)), DampingRegime::kCriticallyDamped);
  EXPECT_EQ(Regime(System(50, 4)), DampingRegime::kUnderDamped);
  EXPECT_EQ(Regime(System(8, 8, 2.0)), DampingRegime::kCriticallyDamped);
  EXPECT_DOUBLE_EQ(Gamma(System(20, 12)), 144.0 - 80.0);
}

TEST(OneDof, InitialConditionsAreThoseOfTheImpact) {
  for (const OneDofSystem& s : Cases()) {
    SCOPED_TRACE(Name(s));
    EXPECT_EQ(Position(s, 0.0), 0.0);
    EXPECT_NEAR(Velocity(s, 0.0), s.v0, 1e-15);
    EXPECT_NEAR(Force(s, 0.0), -s.damping * s.v0, 1e-12);  // Eq. 3.15 at t = 0
  }
}

TEST(OneDof, ClosedFormsMatchRk4InEveryRegime) {
  const std::vector<double> times{0.001, 0.01, 0.05, 0.1, 0.2, 0.37, 0.7, 1.0, 1.6, 2.5, 4.0};
  for (const OneDofSystem& s : Cases()) {
    SCOPED_TRACE(Name(s));
    const std::vector<State> ref = IntegrateRk4(s, times);
    for (size_t i = 0; i < times.size(); ++i) {
      const double t = times[i];
      SCOPED_TRACE("t=" + std::to_string(t));
      EXPECT_NEAR(Position(s, t), ref[i].z, 1e-6);                                     // Eq. 3.11
      EXPECT_NEAR(Velocity(s, t), ref[i].v, 1e-6);                                     // Eq. 3.14
      EXPECT_NEAR(Force(s, t), -s.stiffness * ref[i].z - s.damping * ref[i].v, 1e-6);  // Eq. 3.15
    }
  }
}

TEST(OneDof, ForceIsStiffnessTimesErrorMinusDampingTimesVelocity) {
  for (const OneDofSystem& s : Cases())
    for (double t : {0.0, 0.03, 0.3, 3.0}) {
      SCOPED_TRACE(Name(s) + " t=" + std::to_string(t));
      EXPECT_NEAR(Force(s, t), -s.stiffness * Position(s, t) - s.damping * Velocity(s, t), 1e-9);
    }
}

TEST(OneDof, AcrossTheCriticalBoundaryTheFormsAreContinuous) {
  for (double t : {0.01, 0.3, 1.0, 5.0}) {
    const OneDofSystem crit = System(25, 10), over = System(25, 10 + 1e-9),
                       under = System(25, 10 - 1e-9);
    EXPECT_NEAR(Position(over, t), Position(crit, t), 1e-9);
    EXPECT_NEAR(Position(under, t), Position(crit, t), 1e-9);
    EXPECT_NEAR(Velocity(over, t), Velocity(crit, t), 1e-9);
    EXPECT_NEAR(Force(under, t), Force(crit, t), 1e-8);
  }
  EXPECT_NEAR(*OvershootTime(System(25, 10 + 1e-9)), *OvershootTime(System(25, 10)), 1e-9);
  EXPECT_NEAR(*OvershootTime(System(25, 10 - 1e-9)), *OvershootTime(System(25, 10)), 1e-9);
}

// Eq. 3.13 for the values of Eq. 3.12 (m = 1, g = 9.81, z(0) = 0, ż(0) = −5), with the sign of
// the second term's 10K corrected (as printed, z(0) = −10/√γ).
double ThesisPosition(double k, double b, double t) {
  const double sg = std::sqrt(b * b - 4.0 * k);
  return std::exp(-0.5 * (b - sg) * t) * (-10.0 * k + 9.81 * (b + sg)) / (2.0 * sg * k) -
         std::exp(-0.5 * (b + sg) * t) * (-10.0 * k + 9.81 * (b - sg)) / (2.0 * sg * k) - 9.81 / k;
}

// Eq. 3.15 exactly as printed.
double ThesisForce(double k, double b, double t) {
  const double sg = std::sqrt(b * b - 4.0 * k);
  return -(2.5 * b * b - 5.0 * k - 4.905 * b + (4.905 - 2.5 * b) * sg) *
             std::exp(-0.5 * (b - sg) * t) / sg -
         (-2.5 * b * b + 5.0 * k + 4.905 * b + (4.905 - 2.5 * b) * sg) *
             std::exp(-0.5 * (b + sg) * t) / sg +
         9.81;
}

TEST(OneDof, MatchesTheThesisFormulasForItsNumbers) {
  for (const auto& [k, b] : std::vector<std::pair<double, double>>{{20, 12}, {10, 10}, {5, 25}}) {
    const OneDofSystem s = System(k, b);
    for (double t : {0.0, 0.05, 0.2, 0.8, 2.0}) {
      SCOPED_TRACE(Name(s) + " t=" + std::to_string(t));
      EXPECT_NEAR(Position(s, t), ThesisPosition(k, b, t), 1e-9);  // Eq. 3.13
      EXPECT_NEAR(Force(s, t), ThesisForce(k, b, t), 1e-9);        // Eq. 3.15
    }
  }
  // The printed Eq. 3.13 (second term with +10K) does not start at z(0) = 0.
  const double k = 20, b = 12, sg = std::sqrt(b * b - 4 * k);
  const double printed_z0 = (-10 * k + 9.81 * (b + sg)) / (2 * sg * k) -
                            (10 * k + 9.81 * (b - sg)) / (2 * sg * k) - 9.81 / k;
  EXPECT_NEAR(printed_z0, -10.0 / sg, 1e-12);
}

TEST(OneDof, OvershootTimeIsTheFirstZeroOfTheVelocity) {
  for (const OneDofSystem& s : Cases()) {
    SCOPED_TRACE(Name(s));
    const std::optional<double> t_os = OvershootTime(s);  // Eq. 3.16
    const double horizon = t_os ? *t_os : 20.0;
    // ż keeps the sign of v0 (or of z̈(0) if v0 = 0) on (0, t_os).
    const double sign = s.v0 != 0.0 ? s.v0 : -1.0;
    for (int i = 1; i < 2000; ++i) {
      const double t = horizon * i / 2000.0;
      ASSERT_GT(sign * Velocity(s, t), 0.0) << "t=" << t;
    }
    if (t_os) {
      EXPECT_NEAR(Velocity(s, *t_os), 0.0, 1e-9);
      EXPECT_LT(sign * Velocity(s, *t_os * 1.01), 0.0);
    }
  }
  // Spring-less and over-damped enough: the mass never turns back.
  EXPECT_FALSE(OvershootTime(System(0, 5)).has_value());
  EXPECT_FALSE(OvershootTime(System(1, 30)).has_value());
}

TEST(OneDof, OvershootTimeMatchesEq316) {
  auto printed = [](double k, double b) {  // Eq. 3.16's logarithm's argument, as printed
    const double sg = std::sqrt(b * b - 4.0 * k);
    return -(4905 * b - 2500 * k - 9623.61) /
           (1250 * b * b - 1250 * b * sg - 2500 * k - 4905 * b + 4905 * sg + 9623.61);
  };
  for (const auto& [k, b] :
       std::vector<std::pair<double, double>>{{20, 12}, {30, 11}, {19.7, 11.9}}) {
    const double sg = std::sqrt(b * b - 4.0 * k);
    const std::optional<double> t_os = OvershootTime(System(k, b));
    ASSERT_TRUE(t_os.has_value());
    EXPECT_NEAR(*t_os, std::log(printed(k, b)) / sg, 1e-9);
  }
  // Where the mass settles without turning back, Eq. 3.16 has no positive solution either.
  EXPECT_FALSE(OvershootTime(System(10, 10)).has_value());
  EXPECT_LT(printed(10, 10), 1.0);
}

TEST(OneDof, ExtremaMatchADenseSamplingOfTheRk4Trajectory) {
  for (const OneDofSystem& s : Cases()) {
    if (s.stiffness == 0.0) continue;  // unbounded below
    SCOPED_TRACE(Name(s));
    const double dt = 1e-4;
    std::vector<double> times;
    for (int i = 1; i <= 60000; ++i) times.push_back(dt * i);
    const std::vector<State> ref = IntegrateRk4(s, times);
    double z_lo = 0.0, z_hi = 0.0, f_lo = -s.damping * s.v0, f_hi = f_lo;
    for (const State& x : ref) {
      z_lo = std::min(z_lo, x.z);
      z_hi = std::max(z_hi, x.z);
      const double f = -s.stiffness * x.z - s.damping * x.v;
      f_lo = std::min(f_lo, f);
      f_hi = std::max(f_hi, f);
    }
    const Extrema z = PositionExtrema(s), f = ForceExtrema(s);
    // The closed-form extrema bound the samples and are reached by them within the sampling.
    EXPECT_LE(z.min.value, z_lo + 1e-9);
    EXPECT_GE(z.max.value, z_hi - 1e-9);
    EXPECT_LE(f.min.value, f_lo + 1e-9);
    EXPECT_GE(f.max.value, f_hi - 1e-9);
    if (std::isfinite(z.min.time) && z.min.time < 6.0) {
      EXPECT_NEAR(z.min.value, z_lo, 1e-6);
    }
    if (std::isfinite(z.max.time) && z.max.time < 6.0) {
      EXPECT_NEAR(z.max.value, z_hi, 1e-6);
    }
    if (std::isfinite(f.min.time) && f.min.time < 6.0) {
      EXPECT_NEAR(f.min.value, f_lo, 1e-5);
    }
    if (std::isfinite(f.max.time) && f.max.time < 6.0) {
      EXPECT_NEAR(f.max.value, f_hi, 1e-5);
    }
  }
}

TEST(OneDof, ExtremaLimitsAndUnboundedCases) {
  // Over-damped without turning back: z decreases to z_eq = −m g / K, reached only as t → ∞.
  const Extrema slow = PositionExtrema(System(1, 30));
  EXPECT_DOUBLE_EQ(slow.min.value, -9.81);
  EXPECT_TRUE(std::isinf(slow.min.time));
  // No spring: the mass sinks for ever.
  EXPECT_EQ(PositionExtrema(System(0, 5)).min.value, -std::numeric_limits<double>::infinity());
  // Force: f(0) = −B v0 is the maximum for the thesis's example; f → m g.
  const Extrema f = ForceExtrema(System(20, 12));
  EXPECT_DOUBLE_EQ(f.max.value, 60.0);
  EXPECT_EQ(f.max.time, 0.0);
  EXPECT_THROW(Position(System(-1, 2), 0.1), std::invalid_argument);
  EXPECT_THROW(Velocity(System(1, 2, 0.0), 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace ukemi::gains
