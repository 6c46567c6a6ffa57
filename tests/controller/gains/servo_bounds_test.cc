// gains::StablePdBounds against the sampled system itself: a PD held over each period T on an
// inertia I, stepped exactly, is stable inside the bounds' limits and unstable past them.
#include "controller/gains/servo_bounds.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace ukemi::gains {
namespace {

/// The spectral radius of one period of ẍ = −(K x + B ẋ)/I with the torque held from the
/// period's start (the exact step of a double integrator under a constant torque).
double SpectralRadius(double K, double B, double I, double T) {
  Eigen::Matrix2d A;
  A << 1 - K * T * T / (2 * I), T - B * T * T / (2 * I), -K * T / I, 1 - B * T / I;
  return A.eigenvalues().cwiseAbs().maxCoeff();
}

TEST(StablePdBounds, AreTheShareOfTheSampledPdsStabilityLimits) {
  const double I = 0.02, T = 0.005;
  const PdBounds full = StablePdBounds(I, T, 1.0);
  EXPECT_DOUBLE_EQ(full.K, I / (T * T));
  EXPECT_DOUBLE_EQ(full.B, 2 * I / T);
  const PdBounds half = StablePdBounds(I, T);
  EXPECT_DOUBLE_EQ(half.K, 0.5 * full.K);
  EXPECT_DOUBLE_EQ(half.B, 0.5 * full.B);
  // B critical, K just under and just over I/T²: the limit the K bound is the share of.
  for (const double s : {0.5, 0.99}) {
    const double K = s * full.K;
    EXPECT_LT(SpectralRadius(K, 2 * std::sqrt(K * I), I, T), 1.0) << s;
  }
  const double K = 1.02 * full.K;
  EXPECT_GT(SpectralRadius(K, 2 * std::sqrt(K * I), I, T), 1.0);
  // Any K within its bound with B between K T/2 and the B bound is stable; B past 2I/T is not.
  for (const double k : {0.01, 0.2, 0.5})
    for (const double b : {0.6, 0.8, 1.0}) {
      const double Kk = k * full.K;
      const double Bb = std::max(b * half.B, 0.51 * Kk * T);
      EXPECT_LT(SpectralRadius(Kk, Bb, I, T), 1.0) << k << " " << b;
    }
  EXPECT_GT(SpectralRadius(0.1 * full.K, 1.02 * full.B, I, T), 1.0);
  // A spring with no damping, sampled, is unstable however soft: the K T/2 < B side.
  EXPECT_GT(SpectralRadius(0.01 * full.K, 0, I, T), 1.0);
}

TEST(StablePdBounds, NoInertiaOrPeriodGivesNoGain) {
  EXPECT_EQ(StablePdBounds(0, 0.005).K, 0);
  EXPECT_EQ(StablePdBounds(0.1, 0).B, 0);
  EXPECT_EQ(StablePdBounds(std::nan(""), 0.005).K, 0);
}

}  // namespace
}  // namespace ukemi::gains
