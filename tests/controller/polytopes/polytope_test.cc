// The pure geometry of controller/polytopes, the box images (thesis Eq. 4.6–4.8, Appendix A):
//   - a full-rank 3-joint box image is a parallelepiped with known vertices and facet planes;
//   - a planar 2-link arm's image in 3-D is a flat parallelogram (dimension 2, slab rows);
//   - random boxes: H and V agree, the hull holds every corner, and the counts are those of a
//     generic 3-D zonotope (n² − n + 2 vertices, n(n − 1) facets);
//   - the closed-form zonotope (ZonotopeBoxImage) with parallel, coplanar and null generators
//     against the CGAL hull of all corners, and generators parallel or coplanar up to the
//     tolerance (whichever path BoxImage takes, H/V agree and every corner is inside);
//   - rank 2, 1, 0 maps: dimension, vertices and H-rep right, no throw;
//   - ConvexHull the same bit for bit in every call.
// The friction pyramid and the intersections are in intersect_test.cc.
#include "controller/polytopes/polytope.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "tests/controller/polytopes/checks.h"

namespace ukemi::polytopes {
namespace {

using testing::Corners;
using testing::ExpectConsistent;
using testing::ExpectHasRow;
using testing::ExpectSameVertices;
using testing::kInf;
using testing::Scale;

TEST(BoxImage, FullRankThreeJointsIsTheParallelepiped) {
  Eigen::Matrix3d C;
  C << 2.0, 0.5, 0.0, 0.3, 1.0, 0.2, 0.0, -0.4, 1.5;
  const Eigen::Vector3d d(1.0, -2.0, 3.0);
  const Eigen::Vector3d lo(-1.0, -2.0, -0.5), hi(2.0, 1.0, 0.5);
  const Polytope p = BoxImage(C, d, lo, hi);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.dimension, 3);
  ExpectSameVertices(p.vertices, Corners(C, d, lo, hi), 1e-12);
  // τ = C⁻¹ (f − d) in the box: the facets are the rows of C⁻¹, normalized.
  const Eigen::Matrix3d Ci = C.inverse();
  ASSERT_EQ(p.H.rows(), 6);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d r = Ci.row(i).transpose();
    const double len = r.norm();
    ExpectHasRow(p.H, r / len, (hi(i) + r.dot(d)) / len, 1e-9);
    ExpectHasRow(p.H, -r / len, (-lo(i) - r.dot(d)) / len, 1e-9);
  }
  for (const auto& f : p.faces) EXPECT_EQ(f.size(), 4u);
  ExpectConsistent(p, 4);
}

TEST(BoxImage, PlanarTwoLinkArmIsAFlatParallelogram) {
  // Statics of a planar arm (links 0.3 m, 0.25 m at q = (0.4, 1.1) rad): F = −J⁻ᵀ τ + d in the
  // arm's plane z = 0.7, the vertices are the four images of (±τ̄₁, ±τ̄₂).
  const double l1 = 0.3, l2 = 0.25, q1 = 0.4, q12 = 0.4 + 1.1;
  Eigen::Matrix2d J;
  J << -l1 * std::sin(q1) - l2 * std::sin(q12), -l2 * std::sin(q12),
      l1 * std::cos(q1) + l2 * std::cos(q12), l2 * std::cos(q12);
  Eigen::Matrix<double, 3, 2> C = Eigen::Matrix<double, 3, 2>::Zero();
  C.topRows<2>() = -J.transpose().inverse();
  const Eigen::Vector3d d(5.0, -20.0, 0.7);
  const Eigen::Vector2d tau_max(40.0, 25.0);
  const Polytope p = BoxImage(C, d, -tau_max, tau_max);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.dimension, 2);
  std::vector<Eigen::Vector3d> expected;
  for (double s1 : {-1.0, 1.0})
    for (double s2 : {-1.0, 1.0})
      expected.push_back(C * Eigen::Vector2d(s1 * tau_max(0), s2 * tau_max(1)) + d);
  ExpectSameVertices(p.vertices, expected, 1e-9);
  // |τ_i| = |(−Jᵀ (f − d))_i| ≤ τ̄_i: rows ±J_iᵀ (columns of J) normalized, and the plane z = 0.7.
  ASSERT_EQ(p.H.rows(), 6);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d r(J(0, i), J(1, i), 0.0);
    const double len = r.norm();
    ExpectHasRow(p.H, r / len, (tau_max(i) + r.dot(d)) / len, 1e-9);
    ExpectHasRow(p.H, -r / len, (tau_max(i) - r.dot(d)) / len, 1e-9);
  }
  ExpectHasRow(p.H, Eigen::Vector3d::UnitZ(), 0.7, 1e-12);
  ExpectHasRow(p.H, -Eigen::Vector3d::UnitZ(), -0.7, 1e-12);
  ASSERT_EQ(p.faces.size(), 1u);
  EXPECT_EQ(p.faces[0].size(), 4u);
  ExpectConsistent(p, 2);
  EXPECT_GT(p.H.MaxViolation(d + Eigen::Vector3d(0, 0, 1e-6)), 0.0);
  EXPECT_LE(p.H.MaxViolation(d), 0.0);
}

class RandomBox : public ::testing::TestWithParam<int> {};

TEST_P(RandomBox, HAndVAgreeAndTheHullHoldsEveryCorner) {
  const int n = GetParam();
  std::mt19937 rng(100 + n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3Xd C(3, n);
    for (int j = 0; j < n; ++j) C.col(j) = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 10.0;
    const Eigen::Vector3d d(100 * u(rng), 100 * u(rng), 100 * u(rng));
    Eigen::VectorXd lo(n), hi(n);
    for (int j = 0; j < n; ++j) {
      lo(j) = -1.0 - 50.0 * std::abs(u(rng));
      hi(j) = 1.0 + 50.0 * std::abs(u(rng));
    }
    const Polytope p = BoxImage(C, d, lo, hi);
    ASSERT_TRUE(p.ok());
    ASSERT_EQ(p.dimension, 3);
    ExpectConsistent(p);
    // A generic zonotope of n generators in R³.
    EXPECT_EQ(p.num_vertices(), n * n - n + 2);
    EXPECT_EQ(p.H.rows(), n * (n - 1));
    const double tol = 1e-9 * Scale(p.vertices);
    const Eigen::Matrix3Xd corners = BoxImageCorners(C, d, lo, hi);
    for (Eigen::Index i = 0; i < corners.cols(); ++i)
      EXPECT_LE(p.H.MaxViolation(corners.col(i)), tol);
    // The vertices are box corners (up to the rounding of their sums).
    for (Eigen::Index i = 0; i < p.vertices.cols(); ++i) {
      double best = kInf;
      for (Eigen::Index k = 0; k < corners.cols(); ++k)
        best = std::min(best, (corners.col(k) - p.vertices.col(i)).norm());
      EXPECT_LE(best, 1e-12 * Scale(corners));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Joints, RandomBox, ::testing::Values(3, 4, 6, 7));

TEST(ConvexHull, IsTheSameBitForBitInEveryCall) {
  // CGAL's convex_hull_3 lists the same hull in varying orders from call to call; the polytope
  // must not (the preview's plans are compared bit for bit across thread counts).
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  Eigen::Matrix3Xd C(3, 7);
  for (double& x : C.reshaped()) x = gauss(rng);
  const Eigen::VectorXd hi = Eigen::VectorXd::Ones(7);
  const Eigen::Matrix3Xd corners = BoxImageCorners(C, Eigen::Vector3d::Zero(), -hi, hi);
  const Polytope first = ConvexHull(corners);
  const HRep cone = FrictionCone(Eigen::Vector3d(0.2, 0, 1), 0.6, 4);
  const Polytope cut = Intersect(first, cone);
  ASSERT_TRUE(first.ok() && cut.ok());
  for (int call = 0; call < 8; ++call) {
    const Polytope again = ConvexHull(corners);
    EXPECT_EQ(again.vertices, first.vertices) << call;
    EXPECT_EQ(again.H.G, first.H.G) << call;
    EXPECT_EQ(again.H.h, first.H.h) << call;
    EXPECT_EQ(again.faces, first.faces) << call;
    EXPECT_EQ(Intersect(again, cone).vertices, cut.vertices) << call;
  }
}

TEST(BoxImage, DegenerateGeneratorsGiveTheHullOfAllCorners) {
  // A null column, two parallel columns, three coplanar ones: the pruned candidates of BoxImage
  // and the hull of all 2ⁿ corners give the same polytope.
  Eigen::Matrix3Xd C(3, 8);
  C.col(0) << 1.0, 0.2, -0.3;
  C.col(1) = -2.5 * C.col(0);
  C.col(2) << 0.0, 1.0, 0.4;
  C.col(3) = 0.7 * C.col(0) - 1.3 * C.col(2);
  C.col(4) << 0.3, -0.2, 1.0;
  C.col(5).setZero();
  C.col(6) << -0.6, 0.9, 0.1;
  C.col(7) << 0.2, 0.2, 0.2;
  const Eigen::Vector3d d(3.0, -1.0, 2.0);
  Eigen::VectorXd lo(8), hi(8);
  lo << -1, -2, -1, -0.5, -3, -1, -1, -2;
  hi << 2, 1, 1, 0.5, 1, 1, 2, 2;
  const Polytope p = BoxImage(C, d, lo, hi);
  const Polytope all = ConvexHull(BoxImageCorners(C, d, lo, hi));
  ASSERT_TRUE(p.ok());
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(p.dimension, 3);
  ExpectConsistent(p);
  // The same set: each inside the other. (The hull of all corners may keep, as vertices, corners
  // that are in exact arithmetic on an edge or a face, e.g. from the parallel columns: rounding
  // puts them a hair outside. Those are within the tolerance of the pruned hull.)
  const double tol = 1e-9 * Scale(all.vertices);
  for (Eigen::Index i = 0; i < all.vertices.cols(); ++i)
    EXPECT_LE(p.H.MaxViolation(all.vertices.col(i)), tol) << all.vertices.col(i).transpose();
  for (Eigen::Index i = 0; i < p.vertices.cols(); ++i)
    EXPECT_LE(all.H.MaxViolation(p.vertices.col(i)), tol) << p.vertices.col(i).transpose();
  EXPECT_GE(p.num_vertices(), all.num_vertices() - 4);
}

TEST(ZonotopeBoxImage, IsTheHullOfAllCornersWithParallelAndCoplanarGenerators) {
  // Random maps with repeated directions (parallel columns, either sign), columns in the plane of
  // two others and null columns: the closed form against the CGAL hull of all 2ⁿ corners (same
  // vertices, same facets), H/V consistent, and the same bit for bit on every call.
  std::mt19937 rng(300);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 4 + trial % 5;
    Eigen::Matrix3Xd C(3, n);
    for (int j = 0; j < n; ++j) {
      const int kind = j < 3 ? 0 : static_cast<int>(std::floor(4.0 * std::abs(u(rng))));
      if (kind == 1) {
        C.col(j) = (2.0 * u(rng)) * C.col(j - 1 - (trial % (j - 1)));  // Parallel.
      } else if (kind == 2) {
        C.col(j) = u(rng) * C.col(0) + u(rng) * C.col(1);  // Coplanar with 0 and 1.
      } else if (kind == 3 && trial % 3 == 0) {
        C.col(j).setZero();
      } else {
        C.col(j) = 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      }
    }
    const Eigen::Vector3d d(100 * u(rng), 100 * u(rng), 100 * u(rng));
    Eigen::VectorXd lo(n), hi(n);
    for (int j = 0; j < n; ++j) {
      lo(j) = -1.0 - 5.0 * std::abs(u(rng));
      hi(j) = 1.0 + 5.0 * std::abs(u(rng));
    }
    SCOPED_TRACE(trial);
    const Polytope z = ZonotopeBoxImage(C, d, lo, hi);
    ASSERT_TRUE(z.ok());
    ASSERT_EQ(z.dimension, 3);
    ExpectConsistent(z, 4);  // Zonotope facets are zonogons: at least 4 vertices.
    const Polytope all = ConvexHull(BoxImageCorners(C, d, lo, hi));
    ASSERT_TRUE(all.ok());
    const double tol = 1e-9 * Scale(all.vertices);
    EXPECT_EQ(z.num_vertices(), all.num_vertices());
    EXPECT_EQ(z.H.rows(), all.H.rows());
    for (Eigen::Index i = 0; i < all.vertices.cols(); ++i)
      EXPECT_LE(z.H.MaxViolation(all.vertices.col(i)), tol);
    for (Eigen::Index i = 0; i < z.vertices.cols(); ++i) {
      EXPECT_LE(all.H.MaxViolation(z.vertices.col(i)), tol);
      double best = kInf;
      for (Eigen::Index k = 0; k < all.vertices.cols(); ++k)
        best = std::min(best, (all.vertices.col(k) - z.vertices.col(i)).norm());
      EXPECT_LE(best, tol);
    }
    for (int k = 0; k < z.H.rows(); ++k)
      ExpectHasRow(all.H, z.H.G.row(k).transpose(), z.H.h(k), 1e-7);
    const Polytope again = BoxImage(C, d, lo, hi);
    EXPECT_EQ(again.vertices, z.vertices);
    EXPECT_EQ(again.H.G, z.H.G);
    EXPECT_EQ(again.H.h, z.H.h);
    EXPECT_EQ(again.faces, z.faces);
  }
}

TEST(BoxImage, NearlyParallelAndNearlyCoplanarGeneratorsAtTheTolerance) {
  // Generators parallel or coplanar up to perturbations around the tolerance (1e-9): whichever
  // path BoxImage takes (closed form or hull), the polytope holds every corner, H and V agree,
  // and the cut by a cone holds its vertices in both.
  std::mt19937 rng(400);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double deltas[] = {1e-6, 1e-8, 1e-9, 3e-10, 1e-10, 1e-12, 1e-15, 0.0};
  for (int trial = 0; trial < 64; ++trial) {
    const int n = 5 + trial % 3;
    const double delta = deltas[trial % 8];
    Eigen::Matrix3Xd C(3, n);
    for (int j = 0; j < 3; ++j) C.col(j) = 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (int j = 3; j < n; ++j) {
      const Eigen::Vector3d noise = 10.0 * delta * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Vector3d base = (trial + j) % 2
                                       ? Eigen::Vector3d(1.7 * C.col(j % 3))
                                       : Eigen::Vector3d(0.6 * C.col(0) - 1.1 * C.col(1));
      C.col(j) = base + noise;
    }
    const Eigen::Vector3d d(5 * u(rng), 5 * u(rng), 40.0 + 5 * u(rng));
    const Eigen::VectorXd hi = Eigen::VectorXd::Ones(n);
    SCOPED_TRACE(trial);
    const Polytope p = BoxImage(C, d, -hi, hi);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p.dimension, 3);
    ExpectConsistent(p);
    const double tol = 1e-9 * Scale(p.vertices);
    const Eigen::Matrix3Xd corners = BoxImageCorners(C, d, -hi, hi);
    for (Eigen::Index i = 0; i < corners.cols(); ++i)
      EXPECT_LE(p.H.MaxViolation(corners.col(i)), tol);
    const HRep cone = FrictionCone(Eigen::Vector3d::UnitZ(), 0.5, 6);
    const Polytope cut = Intersect(p, cone);
    ASSERT_NE(cut.status, PolytopeStatus::kNonFinite);
    if (!cut.ok()) continue;
    if (cut.dimension == 3) ExpectConsistent(cut);
    for (Eigen::Index i = 0; i < cut.vertices.cols(); ++i) {
      EXPECT_LE(p.H.MaxViolation(cut.vertices.col(i)), tol);
      EXPECT_LE(cone.MaxViolation(cut.vertices.col(i)), tol);
    }
  }
}

TEST(ZonotopeBoxImage, DeclinesRankBelowThreeAndBadInput) {
  Eigen::Matrix<double, 3, 4> C = Eigen::Matrix<double, 3, 4>::Zero();
  C.topRows<2>() << 1, 0, 1, 2, 0, 1, 1, -1;
  const Eigen::VectorXd hi = Eigen::VectorXd::Ones(4);
  EXPECT_EQ(ZonotopeBoxImage(C, Eigen::Vector3d::Zero(), -hi, hi).status, PolytopeStatus::kEmpty);
  EXPECT_EQ(BoxImage(C, Eigen::Vector3d::Zero(), -hi, hi).dimension, 2);
  Eigen::VectorXd inf = hi;
  inf(2) = kInf;
  EXPECT_EQ(
      ZonotopeBoxImage(Eigen::Matrix3Xd::Identity(3, 4), Eigen::Vector3d::Zero(), -hi, inf).status,
      PolytopeStatus::kNonFinite);
  EXPECT_THROW(ZonotopeBoxImage(C, Eigen::Vector3d::Zero(), hi, -hi), std::invalid_argument);
}

TEST(BoxImage, RankTwoIsAPolygonInItsPlane) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 3, 2> B;
  B << 1.0, 0.2, -0.5, 1.0, 0.3, -0.7;
  Eigen::Matrix<double, 2, 6> R;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 6; ++j) R(i, j) = u(rng);
  const Eigen::Matrix3Xd C = B * R;
  const Eigen::Vector3d d(1.0, 2.0, 3.0);
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(6), hi = 2.0 * Eigen::VectorXd::Ones(6);
  const Polytope p = BoxImage(C, d, lo, hi);
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.dimension, 2);
  EXPECT_EQ(p.num_vertices(), 12);  // A generic 2-D zonotope of 6 generators.
  EXPECT_EQ(p.H.rows(), 12 + 2);
  ExpectConsistent(p, 2);
  const Eigen::Vector3d nrm = B.col(0).cross(B.col(1)).normalized();
  for (Eigen::Index i = 0; i < p.vertices.cols(); ++i)
    EXPECT_NEAR(nrm.dot(p.vertices.col(i) - d), 0.0, 1e-12);
  const Eigen::Matrix3Xd corners = BoxImageCorners(C, d, lo, hi);
  for (Eigen::Index i = 0; i < corners.cols(); ++i)
    EXPECT_LE(p.H.MaxViolation(corners.col(i)), 1e-9 * Scale(corners));
  EXPECT_GT(p.H.MaxViolation(d + 1e-6 * nrm), 0.0);
}

TEST(BoxImage, RankOneIsASegmentAndRankZeroAPoint) {
  const Eigen::Vector3d dir(1.0, -2.0, 0.5);
  Eigen::Matrix<double, 1, 4> r;
  r << 1.0, -0.5, 2.0, 0.25;
  const Eigen::Matrix3Xd C = dir * r;
  const Eigen::Vector3d d(0.0, 1.0, -1.0);
  const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(4), hi = Eigen::VectorXd::Ones(4);
  const Polytope seg = BoxImage(C, d, lo, hi);
  ASSERT_TRUE(seg.ok());
  EXPECT_EQ(seg.dimension, 1);
  const double t = r.cwiseAbs().sum();  // max of r·τ over the box
  ExpectSameVertices(seg.vertices, {d + t * dir, d - t * dir}, 1e-12);
  EXPECT_EQ(seg.H.rows(), 6);
  ExpectConsistent(seg, 1);
  EXPECT_GT(seg.H.MaxViolation(d + dir.unitOrthogonal() * 1e-6), 0.0);

  const Polytope point = BoxImage(Eigen::Matrix3Xd::Zero(3, 5), d, -Eigen::VectorXd::Ones(5),
                                  Eigen::VectorXd::Ones(5));
  ASSERT_TRUE(point.ok());
  EXPECT_EQ(point.dimension, 0);
  ExpectSameVertices(point.vertices, {d}, 1e-15);
  EXPECT_EQ(point.H.rows(), 6);
  EXPECT_LE(point.H.MaxViolation(d), 0.0);
  EXPECT_GT(point.H.MaxViolation(d + Eigen::Vector3d(0, 1e-9, 0)), 0.0);
}

TEST(BoxImage, BadInputIsAStatusOrAnException) {
  const Eigen::Matrix3Xd C = Eigen::Matrix3Xd::Identity(3, 3);
  Eigen::Vector3d hi(1.0, kInf, 1.0);
  EXPECT_EQ(BoxImage(C, Eigen::Vector3d::Zero(), -hi, hi).status, PolytopeStatus::kNonFinite);
  EXPECT_EQ(ConvexHull(Eigen::Matrix3Xd(3, 0)).status, PolytopeStatus::kEmpty);
  EXPECT_THROW(
      BoxImage(C, Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(3)),
      std::invalid_argument);
  EXPECT_THROW(
      BoxImage(C, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero()),
      std::invalid_argument);
}

}  // namespace
}  // namespace ukemi::polytopes
