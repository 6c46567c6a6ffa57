// The canonical hull mesh: a known hull's exact vertices and triangles, the facets of a brute-
// force hull, the same mesh for the points in any order, and flat inputs.
#include "controller/geometry/hull_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

namespace ukemi::geometry {
namespace {

Eigen::Matrix3Xd Columns(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = points[i];
  return m;
}

std::vector<Eigen::Vector3d> Gaussian(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(g(rng), g(rng), g(rng));
  return p;
}

TEST(HullMesh, OctahedronHasItsKnownVerticesAndTriangles) {
  // The six unit points on the axes, and interior points CGAL must drop, in a scrambled order.
  std::vector<Eigen::Vector3d> p = {{0, 0, 1},  {1, 0, 0}, {0, -1, 0},
                                    {-1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
  for (const Eigen::Vector3d& q : Gaussian(40, 7)) p.push_back(0.25 * q.normalized());
  const HullMesh mesh = ConvexHullMesh(Columns(p));
  ASSERT_FALSE(mesh.empty());
  // Lexicographic order: (−1,0,0), (0,−1,0), (0,0,−1), (0,0,1), (0,1,0), (1,0,0).
  Eigen::Matrix3Xd vertices(3, 6);
  vertices << -1, 0, 0, 0, 0, 1,  //
      0, -1, 0, 0, 1, 0,          //
      0, 0, -1, 1, 0, 0;
  EXPECT_EQ(mesh.vertices, vertices);
  // One triangle per octant, counter-clockwise from outside, from its smallest index, sorted.
  const std::vector<std::array<int, 3>> triangles = {{0, 1, 3}, {0, 2, 1}, {0, 3, 4}, {0, 4, 2},
                                                     {1, 2, 5}, {1, 5, 3}, {2, 4, 5}, {3, 5, 4}};
  EXPECT_EQ(mesh.triangles, triangles);
  const std::vector<std::pair<int, int>> edges = {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3},
                                                  {1, 5}, {2, 4}, {2, 5}, {3, 4}, {3, 5}, {4, 5}};
  EXPECT_EQ(mesh.Edges(), edges);
}

TEST(HullMesh, TrianglesAreTheBruteForceFacets) {
  // Points in general position: (i, j, k) is a facet iff every other point is strictly below
  // its plane; oriented outward, rotated to the smallest index.
  const Eigen::Matrix3Xd all = Columns(Gaussian(30, 11));
  const HullMesh mesh = ConvexHullMesh(all);
  ASSERT_FALSE(mesh.empty());
  const Eigen::Matrix3Xd& v = mesh.vertices;
  std::vector<std::array<int, 3>> expected;
  const int n = static_cast<int>(v.cols());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        const Eigen::Vector3d normal = (v.col(j) - v.col(i)).cross(v.col(k) - v.col(i));
        const Eigen::VectorXd height = normal.transpose() * (all.colwise() - v.col(i));
        if (height.maxCoeff() <= 1e-12) {
          expected.push_back({i, j, k});
        } else if (height.minCoeff() >= -1e-12) {
          expected.push_back({i, k, j});
        }
      }
    }
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(mesh.triangles, expected);
  // Every hull vertex is one of the points, in lexicographic order.
  for (Eigen::Index c = 1; c < n; ++c) {
    EXPECT_TRUE(std::lexicographical_compare(v.col(c - 1).data(), v.col(c - 1).data() + 3,
                                             v.col(c).data(), v.col(c).data() + 3));
  }
}

TEST(HullMesh, TheSameMeshForThePointsInAnyOrder) {
  std::vector<Eigen::Vector3d> p = Gaussian(200, 5);
  const HullMesh first = ConvexHullMesh(Columns(p));
  ASSERT_FALSE(first.empty());
  std::mt19937 rng(9);
  for (int trial = 0; trial < 8; ++trial) {
    std::shuffle(p.begin(), p.end(), rng);
    const HullMesh again = ConvexHullMesh(Columns(p));
    EXPECT_EQ(again.vertices, first.vertices) << "trial " << trial;
    EXPECT_EQ(again.triangles, first.triangles) << "trial " << trial;
  }
}

TEST(HullMesh, FlatPointsGiveAnEmptyMesh) {
  EXPECT_TRUE(ConvexHullMesh(Eigen::Matrix3Xd(3, 0)).empty());
  EXPECT_TRUE(ConvexHullMesh(Columns({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})).empty());
  std::vector<Eigen::Vector3d> square;
  for (int i = 0; i < 20; ++i) square.emplace_back(i % 5, i % 4, 2.0);
  const HullMesh flat = ConvexHullMesh(Columns(square));
  EXPECT_TRUE(flat.empty());
  EXPECT_EQ(flat.vertices.cols(), 0);
}

}  // namespace
}  // namespace ukemi::geometry
