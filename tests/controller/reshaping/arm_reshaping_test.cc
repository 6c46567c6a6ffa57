// The arm reshaping geometry (thesis Fig. 2.4–2.6, Eq. 2.3) on hand-built configurations.
#include "controller/reshaping/arm_reshaping.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace ukemi::reshaping {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

TEST(ArmDirection, RotatesFromStraightDownTowardTheFall) {
  const Eigen::Vector3d u = ArmDirection(kUp, Eigen::Vector3d(1, 0, -0.3), 0.6);
  EXPECT_NEAR(u.norm(), 1, 1e-12);
  EXPECT_NEAR(u.z(), -std::cos(0.6), 1e-12);
  EXPECT_NEAR(u.x(), std::sin(0.6), 1e-12);  // d^f's vertical part is ignored.
  EXPECT_NEAR(u.y(), 0, 1e-12);
  // A back fall (d^f = −x): the hands lead the fall, behind the shoulders.
  EXPECT_LT(ArmDirection(kUp, -Eigen::Vector3d::UnitX(), 0.6).x(), 0);
  // No horizontal fall direction: straight down.
  EXPECT_TRUE(ArmDirection(kUp, kUp, 0.6).isApprox(-kUp));
}

TEST(ArmDirection, OntoAWallTurnsTowardGravity) {
  // Falling along +x onto a wall whose normal is −x: the hands go below the shoulders.
  const Eigen::Vector3d n(-1, 0, 0);
  const Eigen::Vector3d u = ArmDirection(n, Eigen::Vector3d(1, 0.1, 0), 0.6);
  EXPECT_NEAR(u.x(), std::cos(0.6), 1e-12);
  EXPECT_NEAR(u.z(), -std::sin(0.6), 1e-12);
}

TEST(AimBeside, ReachesTheTargetsLateralOffsetAndKeepsTheSagittalDirection) {
  const Eigen::Vector3d df = Eigen::Vector3d::UnitX(), lateral = kUp.cross(df);  // +y
  const Eigen::Vector3d aim = ArmDirection(kUp, df, 0.6);
  const double reach = 0.5;
  // A target in the sagittal plane leaves the aim as it is.
  EXPECT_TRUE(AimBeside(aim, Eigen::Vector3d(0.8, 0, -0.4), lateral, reach).isApprox(aim, 1e-12));
  // 0.2 m to the right: a hand of that reach along the result is 0.2 m to the right, and the
  // result seen in the sagittal plane is still the aim (δ = 0.6 rad from straight down).
  const Eigen::Vector3d u = AimBeside(aim, Eigen::Vector3d(0.8, -0.2, -0.4), lateral, reach);
  EXPECT_NEAR(u.norm(), 1, 1e-12);
  EXPECT_NEAR(reach * u.y(), -0.2, 1e-12);
  EXPECT_NEAR(std::atan2(u.x(), -u.z()), 0.6, 1e-12);
  // Farther than the reach: 0.9 reach to that side, never sideways.
  EXPECT_NEAR(reach * AimBeside(aim, Eigen::Vector3d(0, 3, 0), lateral, reach).y(), 0.45, 1e-12);
  // A lateral axis not orthogonal to the aim only counts for its orthogonal part.
  const Eigen::Vector3d v = AimBeside(aim, Eigen::Vector3d(0.8, -0.2, -0.4), lateral + aim, reach);
  EXPECT_TRUE(v.isApprox(u, 1e-12));
}

TEST(ShoulderAngle, InvertsArmDirectionWithTheSignOfTheFall) {
  const Eigen::Vector3d df(0.6, 0.8, 0);
  for (double delta : {-0.8, -0.2, 0.0, 0.35, 1.2})
    EXPECT_NEAR(ShoulderAngle(kUp, df, 0.55 * ArmDirection(kUp, df, delta)), delta, 1e-12);
  // The hand behind the shoulder in a front fall is a negative angle (Fig. 2.4's sign rule).
  EXPECT_LT(ShoulderAngle(kUp, Eigen::Vector3d::UnitX(), Eigen::Vector3d(-0.1, 0, -0.5)), 0);
}

TEST(BackFallShoulder, SolvesEq23OnTheCircleAndThePlane) {
  // Shoulder 0.4 m above the buttock, arm 0.5 m long, offset 0.05 m: h = 0.45, s = √(0.25 −
  // 0.2025).
  const Eigen::Vector3d O(0, 0, 0.9), Pb(0.1, 0.2, 0.5), df(-1, 0, 0);
  const BackFallShoulder b = SolveBackFallShoulder(O, 0.5, Pb, kUp, df, 0.05);
  ASSERT_TRUE(b.reachable);
  const double s = std::sqrt(0.25 - 0.45 * 0.45);
  for (const Eigen::Vector3d& p : {b.p_plus, b.p_minus}) {
    EXPECT_NEAR((p - (Pb - 0.05 * kUp)).dot(kUp), 0, 1e-12);  // Eq. 2.3, first row.
    EXPECT_NEAR((p - O).squaredNorm(), 0.25, 1e-12);          // Eq. 2.3, second row.
    EXPECT_NEAR(p.y(), O.y(), 1e-12);                         // In the sagittal plane of O.
  }
  EXPECT_NEAR(b.p_plus.x(), -s, 1e-12);  // Toward d^f, behind the shoulder.
  EXPECT_NEAR(b.p_minus.x(), s, 1e-12);
  EXPECT_NEAR(b.delta_plus, std::atan2(s, 0.45), 1e-12);
  EXPECT_NEAR(b.delta_minus, -b.delta_plus, 1e-12);
  // And δ⁺ is the ShoulderAngle of OP⁺.
  EXPECT_NEAR(ShoulderAngle(kUp, df, b.p_plus - O), b.delta_plus, 1e-12);
}

TEST(BackFallShoulder, UnreachablePlaneIsReported) {
  const Eigen::Vector3d O(0, 0, 1.2), Pb(0, 0, 0.5), df(-1, 0, 0);
  EXPECT_FALSE(SolveBackFallShoulder(O, 0.5, Pb, kUp, df, 0.05).reachable);  // Too high.
  EXPECT_FALSE(SolveBackFallShoulder(Eigen::Vector3d(0, 0, 0.3), 0.5, Pb, kUp, df, 0.05)
                   .reachable);  // The shoulder already below the plane.
  EXPECT_FALSE(SolveBackFallShoulder(O, 0.9, Pb, kUp, kUp, 0.05).reachable);  // No direction.
}

TEST(ElbowFlexion, YoshikawaOptimumUnlessTheBackFallBoundsIt) {
  EXPECT_NEAR(ElbowFlexion(false, 0.6, 0.26, 0.2, 2.1), M_PI / 2, 1e-12);
  EXPECT_NEAR(ElbowFlexion(false, 0.6, 0.26, 0.2, 1.0), 1.0, 1e-12);  // The joint's range.
  // Back fall: δ ± δ_e/2 both ≥ clearance.
  const double f = ElbowFlexion(true, 0.6, 0.26, 0.2, 2.1);
  EXPECT_NEAR(f, 2 * (0.6 - 0.26), 1e-12);
  EXPECT_GE(0.6 - f / 2, 0.26 - 1e-12);
  // A small δ cannot clear both links: the minimum flexion, never a stretched arm.
  EXPECT_NEAR(ElbowFlexion(true, 0.2, 0.26, 0.2, 2.1), 0.2, 1e-12);
  EXPECT_NEAR(ElbowFlexion(true, 2.0, 0.26, 0.2, 2.1), M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace ukemi::reshaping
