// Fall-singularity measures (thesis §2.2, Def. 1 and Eq. 2.1) on hand-built arms.
#include "controller/singularity/singularity.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace ukemi::singularity {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// ---- Def. 1 ----

TEST(LimbSingularity, StraightArmAlongTheNormalIsSingular) {
  // Hand on the ground at the origin, wrist, elbow, shoulder straight above it.
  const LimbSingularity s =
      LimbSingularityAngle({0, 0, 0}, kUp, {{0, 0, 0.05}, {0, 0, 0.3}, {0, 0, 0.55}});
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.angle_deg, 0.0, 1e-9);
  EXPECT_EQ(s.line_angles_deg.size(), 3u);
}

TEST(LimbSingularity, BentElbowGivesTheSmallestLineAngle) {
  // Contact → wrist vertical would be singular; here wrist offset 45°, forearm 30° from the
  // normal, upper arm 60°.
  const double d = 0.05;
  const Eigen::Vector3d wrist(d, 0, d);
  const Eigen::Vector3d elbow = wrist + 0.25 * Eigen::Vector3d(std::sin(std::numbers::pi / 6), 0,
                                                               std::cos(std::numbers::pi / 6));
  const Eigen::Vector3d shoulder =
      elbow +
      0.25 * Eigen::Vector3d(-std::sin(std::numbers::pi / 3), 0, std::cos(std::numbers::pi / 3));
  const LimbSingularity s = LimbSingularityAngle({0, 0, 0}, -kUp, {wrist, elbow, shoulder});
  ASSERT_TRUE(s.valid);
  ASSERT_EQ(s.line_angles_deg.size(), 3u);
  EXPECT_NEAR(s.line_angles_deg[0], 45.0, 1e-9);
  EXPECT_NEAR(s.line_angles_deg[1], 30.0, 1e-9);
  EXPECT_NEAR(s.line_angles_deg[2], 60.0, 1e-9);
  EXPECT_NEAR(s.angle_deg, 30.0, 1e-9);
  EXPECT_EQ(s.argmin, 1);
}

TEST(LimbSingularity, CoincidentJointsAreOneOrigin) {
  // A 3-DoF shoulder (three origins within 1 cm) above a horizontal upper arm: the lines
  // between the shoulder joints are skipped, the next distinct origin gives the line.
  const std::vector<Eigen::Vector3d> chain = {{0.3, 0, 0.05}, {0.3, 0, 0.3},   {0.3, 0.004, 0.3},
                                              {0, 0, 0.3},    {0.004, 0, 0.3}, {0, 0.005, 0.3},
                                              {0, 0, 0.6}};
  const LimbSingularity s = LimbSingularityAngle({0.3, 0, 0}, kUp, chain);
  ASSERT_TRUE(s.valid);
  // Kept: wrist, elbow (its second joint 4 mm away is skipped), the shoulder group's first
  // origin (the other two within 1 cm of it are skipped), the chest.
  EXPECT_EQ(s.kept_joints, (std::vector<int>{0, 1, 3, 6}));
  ASSERT_EQ(s.line_angles_deg.size(), 4u);
  EXPECT_NEAR(s.line_angles_deg[0], 0.0, 1e-9);
  EXPECT_NEAR(s.line_angles_deg[1], 0.0, 1e-9);
  EXPECT_NEAR(s.line_angles_deg[2], 90.0, 1e-9);
  EXPECT_NEAR(s.line_angles_deg[3], 0.0, 1e-9);
}

TEST(LimbSingularity, InvalidInputs) {
  EXPECT_FALSE(LimbSingularityAngle({0, 0, 0}, {0, 0, 0}, {{0, 0, 1}}).valid);
  EXPECT_FALSE(LimbSingularityAngle({0, 0, 0}, kUp, {}).valid);
  EXPECT_FALSE(LimbSingularityAngle({0, 0, 0}, kUp, {{0, 0, 0.005}}).valid);
}

// ---- Eq. 2.1 ----

// Translational Jacobian of point p for revolute joints (world axis a_j at origin o_j).
Eigen::MatrixXd PointJacobian(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& axes,
                              const std::vector<Eigen::Vector3d>& origins) {
  Eigen::MatrixXd J(3, static_cast<Eigen::Index>(axes.size()));
  for (std::size_t j = 0; j < axes.size(); ++j) {
    J.col(static_cast<Eigen::Index>(j)) = axes[j].cross(p - origins[j]);
  }
  return J;
}

TEST(ClosedLoopSingularity, StraightTwoLinkArmPushedAlongItsLineIsSingular) {
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::MatrixXd J = PointJacobian({0, 0, 0.5}, {y, y}, {{0, 0, 0}, {0, 0, 0.25}});
  const LoopSingularity s = ClosedLoopSingularityAngle({J}, {{0, 0, -100}}, {0, 1});
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.angle_deg, 0.0, 1e-9);
  EXPECT_NEAR(s.torques[0], 0.0, 1e-12);
  EXPECT_NEAR(s.torques[1], 0.0, 1e-12);
}

TEST(ClosedLoopSingularity, BentNinetyDegreesIsFarFromSingular) {
  // Upper link vertical, forearm horizontal, force along the normal: 45° on the base joint (its
  // lever is the diagonal), 90° on the elbow (force orthogonal to the forearm).
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::MatrixXd J = PointJacobian({0.25, 0, 0.25}, {y, y}, {{0, 0, 0}, {0, 0, 0.25}});
  const LoopSingularity s = ClosedLoopSingularityAngle({J}, {{0, 0, 100}}, {0, 1});
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.angles_deg[0], 45.0, 1e-9);
  EXPECT_NEAR(s.angles_deg[1], 90.0, 1e-9);
  EXPECT_NEAR(s.angle_deg, 45.0, 1e-9);
  EXPECT_EQ(s.argmin, 0);
  EXPECT_GE(s.angle_deg, kMinSingularityAngleDeg);
}

TEST(ClosedLoopSingularity, SymmetricTwoContactLoopCancels) {
  // A torso roll joint (axis x at the origin) with both hands on the ground at y = ±0.3 under
  // it, equal vertical forces: each hand alone torques the joint, together they cancel.
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::MatrixXd Jl = PointJacobian({0.2, 0.3, -0.5}, {x}, {{0, 0, 0}});
  const Eigen::MatrixXd Jr = PointJacobian({0.2, -0.3, -0.5}, {x}, {{0, 0, 0}});
  const Eigen::Vector3d F(0, 0, 80);
  EXPECT_GT(ClosedLoopSingularityAngle({Jl}, {F}, {0}).angle_deg, 10.0);
  const LoopSingularity s = ClosedLoopSingularityAngle({Jl, Jr}, {F, F}, {0});
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.angle_deg, 0.0, 1e-9);
  // Unequal forces: no longer singular.
  EXPECT_GT(ClosedLoopSingularityAngle({Jl, Jr}, {F, 0.5 * F}, {0}).angle_deg, 5.0);
}

TEST(ClosedLoopSingularity, ZeroColumnsAreSkippedAndBadInputsInvalid) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 3);
  J.col(1) = Eigen::Vector3d(1, 0, 0);
  const LoopSingularity s = ClosedLoopSingularityAngle({J}, {{1, 1, 0}}, {0, 1, 2});
  ASSERT_TRUE(s.valid);
  EXPECT_TRUE(std::isnan(s.angles_deg[0]));
  EXPECT_TRUE(std::isnan(s.angles_deg[2]));
  EXPECT_NEAR(s.angle_deg, 45.0, 1e-9);
  EXPECT_EQ(s.argmin, 1);
  EXPECT_FALSE(ClosedLoopSingularityAngle({J}, {}, {1}).valid);
  EXPECT_FALSE(ClosedLoopSingularityAngle({J}, {{0, 0, 0}}, {1}).valid);
  EXPECT_FALSE(ClosedLoopSingularityAngle({J}, {{1, 0, 0}}, {0, 2, 7}).valid);
}

TEST(ForceFraction, TenDegreesIsAbout17Percent) {
  EXPECT_NEAR(ForceFraction(kMinSingularityAngleDeg), 0.1736, 1e-4);
}

}  // namespace
}  // namespace ukemi::singularity
