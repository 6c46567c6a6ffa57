// The friction pyramid of controller/polytopes and its intersection with box images (thesis
// Eq. 4.7–4.8): the pyramid inscribed in the cone; a box straddling the cone (a truncated
// pyramid), outside it (empty), touching it at the apex (a point), a flat polygon clipped in its
// plane, against closed forms and a brute-force vertex enumeration; random intersections whose
// vertices are those of the stacked H-rep; Intersect the same bit for bit in every call.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "controller/polytopes/polytope.h"
#include "tests/controller/polytopes/brute_force.h"
#include "tests/controller/polytopes/checks.h"

namespace ukemi::polytopes {
namespace {

using testing::BruteForceVertices;
using testing::ExpectConsistent;
using testing::ExpectSameVertices;
using testing::Scale;

TEST(Intersect, IsTheSameBitForBitInEveryCall) {
  // The direct assembly of the clipped solid (no hull) is canonical.
  std::mt19937 rng(9);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Matrix3Xd C(3, 6);
    for (double& x : C.reshaped()) x = 10.0 * gauss(rng);
    const Eigen::VectorXd hi = Eigen::VectorXd::Ones(6);
    const Polytope box = BoxImage(C, Eigen::Vector3d(0, 0, 20), -hi, hi);
    const HRep cone = FrictionCone(Eigen::Vector3d(0.1, 0, 1), 0.7, 8);
    const Polytope first = Intersect(box, cone);
    ASSERT_TRUE(first.ok());
    ExpectConsistent(first);
    for (int call = 0; call < 4; ++call) {
      const Polytope again = Intersect(box, cone);
      EXPECT_EQ(again.vertices, first.vertices);
      EXPECT_EQ(again.H.G, first.H.G);
      EXPECT_EQ(again.H.h, first.H.h);
      EXPECT_EQ(again.faces, first.faces);
    }
  }
}

TEST(FrictionCone, PyramidInscribedInTheCone) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  const double mu = 0.6;
  const int ng = 6;
  const HRep cone = FrictionCone(2.0 * n, mu, ng);
  ASSERT_EQ(cone.rows(), ng + 1);
  for (int k = 0; k < cone.rows(); ++k) {
    EXPECT_NEAR(cone.G.row(k).norm(), 1.0, 1e-12);
    EXPECT_EQ(cone.h(k), 0.0);
  }
  EXPECT_LT(cone.MaxViolation(n), 0.0);
  EXPECT_GT(cone.MaxViolation(-n), 0.0);
  // The generators are on the cone's surface and on exactly two pyramid faces.
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  for (int k = 0; k < ng; ++k) {
    const double th = 2 * M_PI * k / ng;
    const Eigen::Vector3d g = n + mu * (std::cos(th) * t1 + std::sin(th) * t2);
    const Eigen::VectorXd s = cone.G * g;
    EXPECT_NEAR(s.maxCoeff(), 0.0, 1e-12);
    EXPECT_EQ((s.array().abs() < 1e-12).count(), 2);
    // Just outside the real cone: outside the pyramid too.
    EXPECT_GT(cone.MaxViolation(g + 1e-3 * (g - n)), 0.0);
  }
  // μ = 0: only the normal ray.
  const HRep flat = FrictionCone(n, 0.0, 4);
  EXPECT_LE(flat.MaxViolation(3.0 * n), 1e-12);
  EXPECT_GT(flat.MaxViolation(n + 1e-3 * t1), 0.0);
  EXPECT_THROW(FrictionCone(n, -0.1, 4), std::invalid_argument);
  EXPECT_THROW(FrictionCone(n, 0.5, 2), std::invalid_argument);
  EXPECT_THROW(FrictionCone(Eigen::Vector3d::Zero(), 0.5, 4), std::invalid_argument);
}

Polytope Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return BoxImage(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), lo, hi);
}

TEST(Intersect, BoxStraddlingTheConeIsATruncatedPyramid) {
  // Cube [−1,1]² × [−0.5,1.5] ∩ pyramid |x| + |y| ≤ 0.5 z (4 generators on the axes): the sides
  // of the cube do not cut; the apex and the top diamond of half-width 0.75 remain.
  const Polytope box = Box({-1, -1, -0.5}, {1, 1, 1.5});
  const Polytope p = Intersect(box, FrictionCone(Eigen::Vector3d::UnitZ(), 0.5, 4));
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.dimension, 3);
  ExpectSameVertices(p.vertices,
                     {{0, 0, 0}, {0.75, 0, 1.5}, {-0.75, 0, 1.5}, {0, 0.75, 1.5}, {0, -0.75, 1.5}},
                     1e-12);
  ExpectConsistent(p);
  // μ = 1: the sides cut the diamond: 8 top vertices, 4 where the cone's edges leave the cube.
  const Polytope q = Intersect(box, FrictionCone(Eigen::Vector3d::UnitZ(), 1.0, 4));
  ASSERT_TRUE(q.ok());
  std::vector<Eigen::Vector3d> expected = {{0, 0, 0}};
  for (double s : {-1.0, 1.0}) {
    expected.push_back({s, 0, 1});
    expected.push_back({0, s, 1});
    for (double t : {-1.0, 1.0}) {
      expected.push_back({s, 0.5 * t, 1.5});
      expected.push_back({0.5 * t, s, 1.5});
    }
  }
  ExpectSameVertices(q.vertices, expected, 1e-12);
  ExpectConsistent(q);
}

TEST(Intersect, OutsideIsEmptyAndTouchingIsAPoint) {
  const HRep cone = FrictionCone(Eigen::Vector3d::UnitZ(), 0.7, 8);
  const Polytope below = Intersect(Box({-1, -1, -3}, {1, 1, -1}), cone);
  EXPECT_EQ(below.status, PolytopeStatus::kEmpty);
  EXPECT_EQ(below.dimension, -1);
  // Beside the cone, above the ground.
  EXPECT_EQ(Intersect(Box({5, -1, 0.1}, {6, 1, 1}), cone).status, PolytopeStatus::kEmpty);
  // A box below the ground with a face at z = 0 around the apex: only the apex.
  const Polytope apex = Intersect(Box({-1, -1, -1}, {1, 1, 0}), cone);
  ASSERT_TRUE(apex.ok());
  EXPECT_EQ(apex.dimension, 0);
  EXPECT_LT(apex.vertices.col(0).norm(), 1e-12);
  // An empty polytope stays empty.
  EXPECT_EQ(Intersect(Polytope{}, cone).status, PolytopeStatus::kEmpty);
}

TEST(Intersect, FlatPolygonIsClippedInItsPlane) {
  // The parallelogram z = 1, |x| ≤ 2, |y| ≤ 1 cut by |x| + |y| ≤ z (4 generators).
  Eigen::Matrix<double, 3, 2> C;
  C << 1, 0, 0, 1, 0, 0;
  const Polytope flat =
      BoxImage(C, Eigen::Vector3d(0, 0, 1), Eigen::Vector2d(-2, -1), Eigen::Vector2d(2, 1));
  ASSERT_EQ(flat.dimension, 2);
  const Polytope p = Intersect(flat, FrictionCone(Eigen::Vector3d::UnitZ(), 1.0, 4));
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.dimension, 2);
  ExpectSameVertices(p.vertices, {{1, 0, 1}, {-1, 0, 1}, {0, 1, 1}, {0, -1, 1}}, 1e-12);
  ExpectConsistent(p, 2);
}

class RandomIntersection : public ::testing::TestWithParam<int> {};

TEST_P(RandomIntersection, VerticesAreThoseOfTheStackedHRep) {
  const int rank = GetParam();
  std::mt19937 rng(200 + rank);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int nonempty = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 6;
    Eigen::Matrix3Xd basis(3, rank);
    for (int i = 0; i < rank; ++i) basis.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    Eigen::MatrixXd R(rank, n);
    for (int i = 0; i < rank; ++i)
      for (int j = 0; j < n; ++j) R(i, j) = u(rng);
    const Eigen::Matrix3Xd C = 10.0 * basis * R;
    const Eigen::Vector3d normal = Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1.0).normalized();
    const Eigen::Vector3d d = 30.0 * normal + 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::VectorXd lo = -Eigen::VectorXd::Ones(n), hi = Eigen::VectorXd::Ones(n);
    const Polytope box = BoxImage(C, d, lo, hi);
    ASSERT_TRUE(box.ok());
    ASSERT_EQ(box.dimension, rank);
    const HRep cone = FrictionCone(normal, 0.3 + 0.5 * std::abs(u(rng)), 4 + 2 * (trial % 3));
    const Polytope p = Intersect(box, cone);
    const double scale = Scale(box.vertices), tol = 1e-9 * scale;
    const std::vector<Eigen::Vector3d> brute = BruteForceVertices(HRep::Stack(box.H, cone), tol);
    if (!p.ok()) {
      EXPECT_EQ(p.status, PolytopeStatus::kEmpty);
      EXPECT_TRUE(brute.empty()) << "trial " << trial;
      continue;
    }
    ++nonempty;
    EXPECT_LE(p.dimension, rank);
    ExpectConsistent(p, std::min(3, p.dimension));
    for (Eigen::Index i = 0; i < p.vertices.cols(); ++i) {
      EXPECT_LE(box.H.MaxViolation(p.vertices.col(i)), tol);
      EXPECT_LE(cone.MaxViolation(p.vertices.col(i)), tol);
    }
    if (rank == 3) ExpectSameVertices(p.vertices, brute, 1e-7 * scale);
  }
  EXPECT_GE(nonempty, 10);
}

INSTANTIATE_TEST_SUITE_P(Rank, RandomIntersection, ::testing::Values(1, 2, 3));

}  // namespace
}  // namespace ukemi::polytopes
