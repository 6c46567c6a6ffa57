#include "controller/detection/support_polygon.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

namespace ukemi::detection {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

TEST(HorizontalFrame, StandardGravityGivesWorldXY) {
  const HorizontalFrame f = HorizontalFrame::FromGravity(V3(0, 0, -9.81));
  EXPECT_TRUE(f.up.isApprox(V3::UnitZ()));
  EXPECT_TRUE(f.e1.isApprox(V3::UnitX()));
  EXPECT_TRUE(f.e2.isApprox(V3::UnitY()));
  EXPECT_DOUBLE_EQ(f.g, 9.81);
  EXPECT_TRUE(f.Project(V3(1, 2, 3)).isApprox(V2(1, 2)));
  EXPECT_TRUE(f.Horizontal(V3(1, 2, 3)).isApprox(V3(1, 2, 0)));
}

TEST(HorizontalFrame, TiltedAndDegenerateGravity) {
  const V3 g(1, 2, -9);
  const HorizontalFrame f = HorizontalFrame::FromGravity(g);
  EXPECT_NEAR(f.up.dot(g.normalized()), -1.0, 1e-12);
  EXPECT_NEAR(f.e1.dot(f.up), 0.0, 1e-12);
  EXPECT_NEAR(f.e2.dot(f.up), 0.0, 1e-12);
  EXPECT_TRUE(f.e1.cross(f.e2).isApprox(f.up));
  const HorizontalFrame fx = HorizontalFrame::FromGravity(V3(-9.81, 0, 0));  // along x
  EXPECT_TRUE(fx.up.isApprox(V3::UnitX()));
  EXPECT_TRUE(fx.e1.cross(fx.e2).isApprox(fx.up));
  const HorizontalFrame f0 = HorizontalFrame::FromGravity(V3::Zero());
  EXPECT_EQ(f0.g, 0.0);
  EXPECT_TRUE(f0.up.isApprox(V3::UnitZ()));
}

TEST(SupportHull, SquareWithInteriorDuplicateAndCollinearPoints) {
  const std::vector<V2> pts{{1, 1}, {0, 0}, {0.5, 0.5}, {1, 0},   {0, 1},    {0.5, 0},
                            {0, 0}, {1, 1}, {0.2, 0.7}, {0, 0.5}, {1, 1e-12}};
  const std::vector<V2> h = ConvexHull(pts);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_TRUE(h[0].isApprox(V2(0, 0)));
  EXPECT_TRUE(h[1].isApprox(V2(1, 0)));
  EXPECT_TRUE(h[2].isApprox(V2(1, 1)));
  EXPECT_TRUE(h[3].isApprox(V2(0, 1)));
  // Counter-clockwise: positive area.
  double area2 = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const V2& a = h[i];
    const V2& b = h[(i + 1) % h.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(area2, 2.0, 1e-12);
}

TEST(SupportHull, DegenerateInputs) {
  EXPECT_TRUE(ConvexHull({}).empty());
  EXPECT_EQ(ConvexHull({{1, 2}}).size(), 1u);
  EXPECT_EQ(ConvexHull({{1, 2}, {1, 2}, {1, 2 + 1e-12}}).size(), 1u);
  const auto seg = ConvexHull({{0, 0}, {2, 2}, {1, 1}, {0.5, 0.5}});
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_TRUE(seg[0].isApprox(V2(0, 0)));
  EXPECT_TRUE(seg[1].isApprox(V2(2, 2)));
  // Vertical collinear points (equal x).
  EXPECT_EQ(ConvexHull({{0, 0}, {0, 1}, {0, 3}}).size(), 2u);
  // Non-finite points are ignored.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ConvexHull({{nan, 0}, {0, 0}}).size(), 1u);
}

TEST(SupportHull, RandomPointsAreInsideTheirHull) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<V2> pts;
    for (int i = 0; i < 3 + trial; ++i) pts.emplace_back(u(rng), u(rng));
    const SupportPolygon poly(pts);
    const auto& h = poly.vertices();
    ASSERT_GE(h.size(), 3u);
    for (std::size_t i = 0; i < h.size(); ++i) {  // strictly convex, counter-clockwise
      const V2 a = h[(i + 1) % h.size()] - h[i];
      const V2 b = h[(i + 2) % h.size()] - h[(i + 1) % h.size()];
      EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0.0);
    }
    for (const V2& p : pts) EXPECT_LE(poly.SignedDistance(p), 1e-12);
    EXPECT_GT(poly.SignedDistance(V2(1.5, 0)), 0.5 - 1e-12);
  }
}

TEST(SupportPolygon, SignedDistanceToSquare) {
  const SupportPolygon sq(std::vector<V2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  ASSERT_EQ(sq.vertices().size(), 4u);
  EXPECT_NEAR(sq.SignedDistance(V2(0.5, 0.5)), -0.5, 1e-12);
  EXPECT_NEAR(sq.SignedDistance(V2(0.9, 0.5)), -0.1, 1e-12);
  EXPECT_NEAR(sq.SignedDistance(V2(1.3, 0.5)), 0.3, 1e-12);
  EXPECT_NEAR(sq.SignedDistance(V2(-0.3, 0.5)), 0.3, 1e-12);
  EXPECT_NEAR(sq.SignedDistance(V2(2, 2)), std::sqrt(2.0), 1e-12);  // nearest is a vertex
  EXPECT_NEAR(sq.SignedDistance(V2(1, 0.5)), 0.0, 1e-12);
}

TEST(SupportPolygon, DegeneratePolygons) {
  EXPECT_EQ(SupportPolygon().SignedDistance(V2(0, 0)), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(SupportPolygon().empty());
  const SupportPolygon pt(std::vector<V2>{{1, 1}});
  EXPECT_NEAR(pt.SignedDistance(V2(4, 5)), 5.0, 1e-12);
  EXPECT_NEAR(pt.SignedDistance(V2(1, 1)), 0.0, 1e-12);
  const SupportPolygon seg(std::vector<V2>{{0, 0}, {2, 0}});
  EXPECT_NEAR(seg.SignedDistance(V2(1, 0.5)), 0.5, 1e-12);
  EXPECT_NEAR(seg.SignedDistance(V2(1, -0.5)), 0.5, 1e-12);
  EXPECT_NEAR(seg.SignedDistance(V2(3, 0)), 1.0, 1e-12);
  EXPECT_NEAR(seg.SignedDistance(V2(1, 0)), 0.0, 1e-12);
}

TEST(SupportPolygon, WorldPointsProjectAlongGravity) {
  // Two feet of four corner points each, at different heights: the z is dropped.
  const std::vector<V3> pts{{0.1, 0.05, 0.0},  {0.1, 0.15, 0.01}, {-0.1, 0.05, 0.0},
                            {-0.1, 0.15, 0.0}, {0.1, -0.05, 0.2}, {0.1, -0.15, 0.0},
                            {-0.1, -0.05, 0},  {-0.1, -0.15, 0}};
  const SupportPolygon poly(pts, HorizontalFrame::FromGravity(V3(0, 0, -9.81)));
  ASSERT_EQ(poly.vertices().size(), 4u);
  EXPECT_NEAR(poly.SignedDistance(V2(0, 0)), -0.1, 1e-12);
  EXPECT_NEAR(poly.SignedDistance(V2(0.15, 0)), 0.05, 1e-12);
}

TEST(SupportPolygon, DistanceToSegment) {
  EXPECT_NEAR(DistanceToSegment(V2(3, 4), V2(0, 0), V2(0, 0)), 5.0, 1e-12);
  EXPECT_NEAR(DistanceToSegment(V2(-1, 1), V2(0, 0), V2(2, 0)), std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace ukemi::detection
