// Arm-workspace polyhedra (thesis §3.2.1) from hand-built point sets.
#include "controller/landing/workspace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace ukemi::landing {
namespace {

std::vector<Eigen::Vector3d> CubeCorners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8; ++i) {
    p.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  }
  return p;
}

std::vector<Eigen::Vector3d> WithInterior(std::vector<Eigen::Vector3d> p, const Eigen::Vector3d& lo,
                                          const Eigen::Vector3d& hi, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    p.emplace_back(lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()),
                   lo.z() + u(rng) * (hi.z() - lo.z()));
  }
  return p;
}

TEST(ConvexHull, CubeHRepresentationVolumeCentroid) {
  const Eigen::Vector3d lo(0, 0, 0), hi(1, 2, 3);
  WorkspaceStatus st;
  const Polyhedron h = ConvexHull(WithInterior(CubeCorners(lo, hi), lo, hi, 200, 1), &st);
  ASSERT_EQ(st, WorkspaceStatus::kOk);
  EXPECT_EQ(h.A.rows(), 6);  // Triangulated faces merged into one plane each.
  EXPECT_EQ(h.vertices.size(), 8u);
  EXPECT_NEAR(h.volume, 6.0, 1e-9);
  EXPECT_TRUE(h.centroid.isApprox(Eigen::Vector3d(0.5, 1, 1.5), 1e-12));
  for (Eigen::Index k = 0; k < h.A.rows(); ++k) EXPECT_NEAR(h.A.row(k).norm(), 1.0, 1e-12);
  EXPECT_TRUE(h.Contains({0.5, 1, 1.5}));
  EXPECT_TRUE(h.Contains({1, 2, 3}));  // A vertex, within tolerance.
  EXPECT_FALSE(h.Contains({1.01, 1, 1}));
  EXPECT_FALSE(h.Contains({0.5, 1, -0.001}));
  EXPECT_TRUE(h.Contains({1.0005, 1, 1}, 1e-3));
  EXPECT_NEAR(h.MaxViolation({1.5, 1, 1}), 0.5, 1e-12);
  EXPECT_TRUE(h.ContainsSegment({0.1, 0.1, 0.1}, {0.9, 1.9, 2.9}));
  EXPECT_FALSE(h.ContainsSegment({0.1, 0.1, 0.1}, {0.9, 2.1, 2.9}));
}

TEST(ConvexHull, TheSamePolyhedronBitForBitForThePointsInAnyOrder) {
  // The hull's mesh is canonical (geometry::ConvexHullMesh): its vertex mean, volume, centroid and
  // facet rows do not depend on the order CGAL or the caller gives the points in.
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(n(rng), 0.5 * n(rng), 0.2 + n(rng));
  WorkspaceStatus st;
  const Polyhedron first = ConvexHull(pts, &st);
  ASSERT_EQ(st, WorkspaceStatus::kOk);
  for (int trial = 0; trial < 6; ++trial) {
    std::shuffle(pts.begin(), pts.end(), rng);
    const Polyhedron again = ConvexHull(pts, &st);
    ASSERT_EQ(st, WorkspaceStatus::kOk);
    EXPECT_EQ(again.A, first.A) << "trial " << trial;
    EXPECT_EQ(again.b, first.b) << "trial " << trial;
    EXPECT_EQ(again.vertices, first.vertices) << "trial " << trial;
    EXPECT_EQ(again.centroid, first.centroid) << "trial " << trial;
    EXPECT_EQ(again.volume, first.volume) << "trial " << trial;
  }
}

TEST(ConvexHull, DegenerateInputsGiveAStatus) {
  WorkspaceStatus st;
  EXPECT_TRUE(ConvexHull({}, &st).empty());
  EXPECT_EQ(st, WorkspaceStatus::kTooFewPoints);
  EXPECT_TRUE(ConvexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, &st).empty());
  EXPECT_EQ(st, WorkspaceStatus::kTooFewPoints);
  // Coplanar square with its interior.
  std::vector<Eigen::Vector3d> flat;
  for (int i = 0; i < 50; ++i) flat.emplace_back(i % 7, i % 5, 2.0);
  EXPECT_TRUE(ConvexHull(flat, &st).empty());
  EXPECT_EQ(st, WorkspaceStatus::kDegenerate);
  // Collinear, coincident.
  EXPECT_TRUE(ConvexHull({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}, &st).empty());
  EXPECT_EQ(st, WorkspaceStatus::kDegenerate);
  EXPECT_TRUE(ConvexHull(std::vector<Eigen::Vector3d>(10, Eigen::Vector3d(1, 2, 3)), &st).empty());
  EXPECT_EQ(st, WorkspaceStatus::kDegenerate);
  EXPECT_TRUE(ConvexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}}, &st).empty());
  EXPECT_EQ(st, WorkspaceStatus::kNonFinite);
  // An empty polyhedron contains nothing.
  EXPECT_FALSE(Polyhedron{}.Contains({0, 0, 0}));
}

TEST(ArmWorkspace, SplitByTheCoronalPlane) {
  const Eigen::Vector3d lo(-1, -1, -1), hi(1, 1, 1);
  const WorkspaceResult r = BuildArmWorkspace(WithInterior(CubeCorners(lo, hi), lo, hi, 100, 2),
                                              Eigen::Vector3d(2, 0, 0));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.message.empty());
  const ArmWorkspace& w = r.workspace;
  EXPECT_TRUE(w.forward.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(w.hull.volume, 8.0, 1e-9);
  EXPECT_NEAR(w.front.volume, 4.0, 1e-9);
  EXPECT_NEAR(w.back.volume, 4.0, 1e-9);
  EXPECT_TRUE(w.front.centroid.isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-9));
  EXPECT_TRUE(w.back.centroid.isApprox(Eigen::Vector3d(-0.5, 0, 0), 1e-9));
  EXPECT_TRUE(w.front.Contains({0.5, 0.9, -0.9}));
  EXPECT_FALSE(w.front.Contains({-0.01, 0, 0}));
  EXPECT_TRUE(w.back.Contains({-0.01, 0, 0}));
  EXPECT_TRUE(w.front.Contains({0, 0.3, 0.3}));  // The section belongs to both.
  EXPECT_TRUE(w.back.Contains({0, 0.3, 0.3}));
}

TEST(ArmWorkspace, ObliquePlaneThroughASphere) {
  // Points on a sphere of radius 0.3 centred at (0.1, 0.2, −0.1), split by a tilted plane.
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d c(0.1, 0.2, -0.1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 2000; ++i)
    pts.push_back(c + 0.3 * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized());
  const Eigen::Vector3d fwd = Eigen::Vector3d(1, 0, 1).normalized();
  const WorkspaceResult r = BuildArmWorkspace(pts, fwd);
  ASSERT_TRUE(r.ok()) << r.message;
  const ArmWorkspace& w = r.workspace;
  EXPECT_NEAR(w.front.volume + w.back.volume, w.hull.volume, 1e-9);
  EXPECT_GT(w.front.centroid.dot(fwd), 0.0);
  EXPECT_LT(w.back.centroid.dot(fwd), 0.0);
  for (const auto& v : w.front.vertices) EXPECT_GE(v.dot(fwd), -1e-9);
  for (const auto& v : w.back.vertices) EXPECT_LE(v.dot(fwd), 1e-9);
  EXPECT_NEAR(w.hull.volume, 4.0 / 3.0 * std::numbers::pi * 0.027, 0.02 * 0.113);
}

TEST(ArmWorkspace, AllPointsInFrontLeavesTheBackEmpty) {
  const Eigen::Vector3d lo(0.1, -1, -1), hi(1, 1, 1);
  const WorkspaceResult r = BuildArmWorkspace(CubeCorners(lo, hi));
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.workspace.front.empty());
  EXPECT_TRUE(r.workspace.back.empty());
  EXPECT_NE(r.message.find("back half empty"), std::string::npos);
}

TEST(ArmWorkspace, BadInputsGiveAStatus) {
  EXPECT_EQ(BuildArmWorkspace({{0, 0, 0}}).status, WorkspaceStatus::kTooFewPoints);
  EXPECT_EQ(BuildArmWorkspace(CubeCorners({0, 0, 0}, {1, 1, 1}), {0, 0, 0}).status,
            WorkspaceStatus::kBadForward);
  EXPECT_EQ(BuildArmWorkspace(CubeCorners({0, 0, 0}, {1, 1, 0})).status,
            WorkspaceStatus::kDegenerate);
  EXPECT_FALSE(BuildArmWorkspace({{0, 0, 0}}).message.empty());
}

}  // namespace
}  // namespace ukemi::landing
