// Stick model and shoulder circles (thesis §3.2.1) on hand-built points.
#include "controller/landing/stick.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ukemi::landing {
namespace {

const Eigen::Vector3d kG(0.0, 0.0, -9.81);

TEST(StickModel, AxisLengthAndTiltForAFrontFallAlongX) {
  const StickModel s = MakeStickModel({0, 0, 0}, {0.1, 0.2, 1.2}, {0.1, -0.2, 1.2}, {1, 0, 0}, kG);
  ASSERT_TRUE(s.valid);
  EXPECT_TRUE(s.tip.isApprox(Eigen::Vector3d(0.1, 0, 1.2)));
  EXPECT_NEAR(s.length, std::hypot(0.1, 1.2), 1e-12);
  EXPECT_TRUE(s.axis.isApprox(Eigen::Vector3d::UnitY()));  // up × d^f
  EXPECT_TRUE(s.up.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(s.tilt, std::atan2(0.1, 1.2), 1e-12);
}

TEST(StickModel, FallDirectionIsProjectedOnTheHorizontalPlane) {
  const StickModel s = MakeStickModel({1, 1, 0}, {1, 1.2, 1}, {1, 0.8, 1}, {0, -2, -5}, kG);
  ASSERT_TRUE(s.valid);
  EXPECT_TRUE(s.fall_direction.isApprox(Eigen::Vector3d(0, -1, 0)));
  EXPECT_TRUE(s.axis.isApprox(Eigen::Vector3d(1, 0, 0)));  // z × (−y) = x
}

TEST(StickModel, VerticalFallDirectionOrZeroGravityIsInvalid) {
  EXPECT_FALSE(MakeStickModel({0, 0, 0}, {0, 0.2, 1}, {0, -0.2, 1}, {0, 0, -1}, kG).valid);
  EXPECT_FALSE(MakeStickModel({0, 0, 0}, {0, 0.2, 1}, {0, -0.2, 1}, {1, 0, 0}, {0, 0, 0}).valid);
  EXPECT_FALSE(MakeStickModel({0, 0, 0}, {0, 0.2, 1}, {0, -0.2, 1}, {0, 0, 0}, kG).valid);
}

TEST(StickModel, FeetPivotProjectsTheFeetMidpointOnTheGround) {
  PlanarSurface ground;
  ground.origin = {0, 0, 0.1};
  const Eigen::Vector3d p = FeetPivot({0.2, 0.1, 0.15}, {0.0, -0.1, 0.05}, ground);
  EXPECT_TRUE(p.isApprox(Eigen::Vector3d(0.1, 0, 0.1)));
}

TEST(ShoulderCircle, CenterIsTheProjectionOnTheAxisAndRadiusTheDistance) {
  const StickModel s = MakeStickModel({0, 0, 0}, {0.0, 0.2, 1.2}, {0.0, -0.2, 1.2}, {1, 0, 0}, kG);
  const ShoulderCircle c = ShoulderTrajectory(s, {0.3, 0.2, 1.2});
  ASSERT_TRUE(c.valid);
  EXPECT_TRUE(c.center.isApprox(Eigen::Vector3d(0, 0.2, 0)));
  EXPECT_NEAR(c.radius, std::hypot(0.3, 1.2), 1e-12);
  EXPECT_TRUE(c.PointAt(0).isApprox(Eigen::Vector3d(0.3, 0.2, 1.2)));
  // The circle stays in the plane y = 0.2 at distance `radius` from its center.
  for (double t : {0.3, 1.0, 2.0}) {
    EXPECT_NEAR(c.PointAt(t).y(), 0.2, 1e-12);
    EXPECT_NEAR((c.PointAt(t) - c.center).norm(), c.radius, 1e-12);
  }
}

TEST(ShoulderCircle, MovesInTheFallDirectionAndDownward) {
  for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                   Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 1, 0)}) {
    const Eigen::Vector3d up_shoulder(0, 0, 1.2);
    const StickModel s = MakeStickModel({0, 0, 0}, up_shoulder, up_shoulder, d, kG);
    const ShoulderCircle c = ShoulderTrajectory(s, up_shoulder);
    ASSERT_TRUE(c.valid);
    const Eigen::Vector3d step = c.PointAt(0.1) - c.PointAt(0.0);
    EXPECT_GT(step.dot(d), 0.0);
    EXPECT_LT(step.z(), 0.0);
    // A quarter turn lays it on the ground ahead.
    EXPECT_TRUE(c.PointAt(std::numbers::pi / 2).isApprox(1.2 * d.normalized(), 1e-12));
  }
}

TEST(ShoulderCircle, ShoulderOnTheAxisOrInvalidStickIsInvalid) {
  const StickModel s = MakeStickModel({0, 0, 0}, {0, 0.2, 1}, {0, -0.2, 1}, {1, 0, 0}, kG);
  EXPECT_FALSE(ShoulderTrajectory(s, {0, 0.7, 0}).valid);
  StickModel bad = s;
  bad.valid = false;
  EXPECT_FALSE(ShoulderTrajectory(bad, {0, 0.2, 1}).valid);
}

}  // namespace
}  // namespace ukemi::landing
