// MPIP and BIP (thesis §3.2.1) on hand-built circles and surfaces.
#include "controller/landing/impact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tests/controller/landing/fixtures.h"

namespace ukemi::landing {
namespace {

using testing::Ground;
using testing::Top;
using testing::WallFacingMinusX;

const Eigen::Vector3d kG(0.0, 0.0, -9.81);

ShoulderCircle UprightCircle(double height = 1.2, double y = 0.2,
                             const Eigen::Vector3d& d = Eigen::Vector3d::UnitX()) {
  const Eigen::Vector3d shoulder(0, y, height);
  const StickModel s = MakeStickModel({0, 0, 0}, shoulder, {0, -y, height}, d, kG);
  return ShoulderTrajectory(s, shoulder);
}

TEST(Mpip, GroundIsMetAfterAQuarterTurn) {
  const auto m = FindMpip(UprightCircle(), Ground());
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->angle, std::numbers::pi / 2, 1e-12);
  EXPECT_TRUE(m->point.isApprox(Eigen::Vector3d(1.2, 0.2, 0), 1e-12));
}

TEST(Mpip, TableTopIsMetAtItsHeightEvenOffThePolygon) {
  // A small table far to the side: the MPIP is on its plane, not on it (Fig. 3.2).
  const auto m = FindMpip(UprightCircle(), Top({5, 5, 0.7}, 0.2, 0.2));
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->point.z(), 0.7, 1e-12);
  EXPECT_NEAR(m->point.x(), std::sqrt(1.2 * 1.2 - 0.7 * 0.7), 1e-12);
  EXPECT_NEAR(m->angle, std::acos(0.7 / 1.2), 1e-12);
}

TEST(Mpip, WallAheadIsMetAtItsPlane) {
  const auto m = FindMpip(UprightCircle(), WallFacingMinusX({0.5, 0, 0.5}, 0.5, 1.0));
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->point.x(), 0.5, 1e-12);
  EXPECT_NEAR(m->point.z(), std::sqrt(1.2 * 1.2 - 0.25), 1e-12);
}

TEST(Mpip, NoneBehindAboveOrFromTheWrongSide) {
  const ShoulderCircle c = UprightCircle();
  // A wall behind, facing the robot: met only after more than a half turn.
  PlanarSurface behind = WallFacingMinusX({-0.5, 0, 0.5}, 0.5, 1.0);
  behind.normal = Eigen::Vector3d::UnitX();
  behind.u = Eigen::Vector3d::UnitY();
  behind.v = Eigen::Vector3d::UnitZ();
  EXPECT_FALSE(FindMpip(c, behind));
  // A ceiling facing down above the circle's top: never reached.
  PlanarSurface ceiling = Ground(2.0);
  ceiling.normal = -Eigen::Vector3d::UnitZ();
  ceiling.v = -Eigen::Vector3d::UnitY();
  EXPECT_FALSE(FindMpip(c, ceiling));
  // A shelf above the shoulder facing up: the shoulder is on its back side.
  EXPECT_FALSE(FindMpip(c, Top({0.5, 0, 1.5}, 1, 1)));
  // A ground beyond the circle's reach (a pit 2 m down).
  EXPECT_FALSE(FindMpip(c, Ground(-2.0)));
  // Invalid circle.
  EXPECT_FALSE(FindMpip(ShoulderCircle{}, Ground()));
}

TEST(Mpip, TiltedStickMeetsTheGroundSooner) {
  // Shoulder already 30° down the fall: 60° to go.
  const double r = 1.2, a = std::numbers::pi / 6;
  const Eigen::Vector3d shoulder(r * std::sin(a), 0.2, r * std::cos(a));
  const StickModel s = MakeStickModel({0, 0, 0}, shoulder, shoulder, {1, 0, 0}, kG);
  const auto m = FindMpip(ShoulderTrajectory(s, shoulder), Ground());
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->angle, std::numbers::pi / 3, 1e-12);
}

TEST(Mpip, ShoulderPastTheLowestPointWithinHalfTurn) {
  // Pit: ground 1.5 m below the pivot, shoulder at radius 1.2: never reached within a half
  // turn; a plane at −1.0 is reached after more than a quarter turn.
  const auto m = FindMpip(UprightCircle(), Ground(-1.0));
  ASSERT_TRUE(m);
  EXPECT_GT(m->angle, std::numbers::pi / 2);
  EXPECT_LT(m->angle, std::numbers::pi);
  EXPECT_NEAR(m->point.z(), -1.0, 1e-12);
  EXPECT_GT(m->point.x(), 0.0);
}

TEST(Mpip, AgreesWithADenseSamplingOfTheCircle) {
  // Random sticks, shoulders and planes: the closed form against the first sign change of the
  // signed distance sampled every 1e-4 rad over [0, π).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int met = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d pivot(u(rng), u(rng), 0.2 * u(rng));
    const Eigen::Vector3d shoulder =
        pivot + Eigen::Vector3d(0.5 * u(rng), 0.5 * u(rng), 1.0 + 0.3 * u(rng));
    const StickModel s = MakeStickModel(pivot, shoulder, shoulder, {u(rng), u(rng), 0}, kG);
    const ShoulderCircle c = ShoulderTrajectory(s, shoulder);
    PlanarSurface plane;
    plane.normal = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    plane.origin = pivot + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const auto m = FindMpip(c, plane);
    const double s0 = plane.SignedDistance(c.PointAt(0));
    double sampled = -1;
    if (s0 > 0) {
      for (double t = 1e-4; t < std::numbers::pi; t += 1e-4) {
        if (plane.SignedDistance(c.PointAt(t)) <= 0) {
          sampled = t;
          break;
        }
      }
    }
    if (!(s0 > 0)) {
      EXPECT_FALSE(m) << trial;  // Shoulder on the back side of the plane.
      continue;
    }
    if (sampled < 0) {
      // Not met, up to a tangency the sampling misses: then the plane is within 1e-5 m.
      if (m) {
        EXPECT_NEAR(plane.SignedDistance(c.PointAt(m->angle - 1e-3)), 0.0, 1e-5) << trial;
      }
      continue;
    }
    ++met;
    ASSERT_TRUE(m) << trial;
    EXPECT_NEAR(m->angle, sampled, 1.1e-4) << trial;
    EXPECT_NEAR(plane.SignedDistance(m->point), 0.0, 1e-12);
    EXPECT_TRUE(m->point.isApprox(c.PointAt(m->angle), 1e-9));
  }
  EXPECT_GT(met, 50);
}

TEST(Polygon, AreaCentroidAndShrink) {
  const std::vector<Eigen::Vector2d> sq = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_NEAR(SignedArea2(sq), 4.0, 1e-12);
  EXPECT_TRUE(PolygonCentroid(sq).isApprox(Eigen::Vector2d(1, 0.5)));
  const auto s = ShrinkConvexPolygon(sq, 0.1);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(SignedArea2(s), 2 * 1.8 * 0.8, 1e-12);
  EXPECT_TRUE(PolygonCentroid(s).isApprox(Eigen::Vector2d(1, 0.5)));
  EXPECT_TRUE(ShrinkConvexPolygon(sq, 0.6).empty());
  // Clockwise input gives the same shrunk polygon (counter-clockwise).
  const std::vector<Eigen::Vector2d> cw(sq.rbegin(), sq.rend());
  EXPECT_NEAR(SignedArea2(ShrinkConvexPolygon(cw, 0.1)), 2 * 1.8 * 0.8, 1e-12);
  // Triangle: inradius of the 3-4-5 right triangle is 1.
  const std::vector<Eigen::Vector2d> tri = {{0, 0}, {4, 0}, {0, 3}};
  const auto t = ShrinkConvexPolygon(tri, 0.5);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_TRUE(PolygonCentroid(t).isApprox(PolygonCentroid(tri) +
                                          0.5 * (Eigen::Vector2d(1, 1) - PolygonCentroid(tri))));
  EXPECT_TRUE(ShrinkConvexPolygon(tri, 1.01).empty());
}

TEST(Polygon, ClosestPoint) {
  const std::vector<Eigen::Vector2d> sq = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_TRUE(ClosestPointInConvexPolygon(sq, {1, 0.5}).isApprox(Eigen::Vector2d(1, 0.5)));
  EXPECT_TRUE(ClosestPointInConvexPolygon(sq, {3, 0.5}).isApprox(Eigen::Vector2d(2, 0.5)));
  EXPECT_TRUE(ClosestPointInConvexPolygon(sq, {-1, -1}).isApprox(Eigen::Vector2d(0, 0)));
  const std::vector<Eigen::Vector2d> cw(sq.rbegin(), sq.rend());
  EXPECT_TRUE(ClosestPointInConvexPolygon(cw, {1, 0.5}).isApprox(Eigen::Vector2d(1, 0.5)));
  EXPECT_TRUE(ClosestPointInConvexPolygon(cw, {1, 3}).isApprox(Eigen::Vector2d(1, 1)));
}

TEST(Bip, InsideFarFromTheEdgesIsTheMpip) {
  const PlanarSurface t = Top({1, 0, 0.7}, 0.5, 0.5);
  EXPECT_TRUE(BestImpactPoint(t, {1.1, 0.2, 0.7}).isApprox(Eigen::Vector3d(1.1, 0.2, 0.7)));
}

TEST(Bip, OutsideIsPulledInsideByTheMargin) {
  const PlanarSurface t = Top({1, 0, 0.7}, 0.5, 0.5);
  // Beyond the +x edge (x = 1.5): the BIP is 5 cm inside it.
  EXPECT_TRUE(BestImpactPoint(t, {2.0, 0.2, 0.7}).isApprox(Eigen::Vector3d(1.45, 0.2, 0.7)));
  // Near the edge but inside: pulled in too.
  EXPECT_TRUE(BestImpactPoint(t, {1.49, 0.2, 0.7}).isApprox(Eigen::Vector3d(1.45, 0.2, 0.7)));
  // Beyond a corner: the shrunk corner.
  EXPECT_TRUE(BestImpactPoint(t, {3, 3, 0.7}, 0.1).isApprox(Eigen::Vector3d(1.4, 0.4, 0.7)));
  // Margin 0: the edge itself.
  EXPECT_TRUE(BestImpactPoint(t, {2.0, 0.2, 0.7}, 0.0).isApprox(Eigen::Vector3d(1.5, 0.2, 0.7)));
}

TEST(Bip, TooSmallForTheMarginIsTheCentroid) {
  const PlanarSurface t = Top({1, 2, 0.7}, 0.03, 0.2);  // 6 cm wide < 2 × 5 cm
  EXPECT_TRUE(BestImpactPoint(t, {5, 5, 0.7}).isApprox(Eigen::Vector3d(1, 2, 0.7)));
}

TEST(Bip, UnboundedIsTheProjection) {
  EXPECT_TRUE(BestImpactPoint(Ground(0.1), {1, 2, 0.3}).isApprox(Eigen::Vector3d(1, 2, 0.1)));
}

TEST(Bip, VerticalWall) {
  const PlanarSurface w = WallFacingMinusX({0.5, 0, 0.5}, 0.5, 1.0);  // z ∈ [0, 1]
  EXPECT_TRUE(BestImpactPoint(w, {0.5, 0.3, 1.2}).isApprox(Eigen::Vector3d(0.5, 0.3, 0.95)));
}

}  // namespace
}  // namespace ukemi::landing
