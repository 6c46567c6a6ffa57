#pragma once
// The polytope tests' shared checks (polytope_test.cc, intersect_test.cc): vertex and row
// membership, and the agreement of a Polytope's H- and V-representations.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "controller/polytopes/polytope.h"

namespace ukemi::polytopes::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline double Scale(const Eigen::Matrix3Xd& v) {
  return std::max(1.0, v.colwise().norm().maxCoeff());
}

// Every expected point is a column of `actual` (to tol) and the counts match.
inline void ExpectSameVertices(const Eigen::Matrix3Xd& actual,
                               const std::vector<Eigen::Vector3d>& expected, double tol) {
  ASSERT_EQ(actual.cols(), static_cast<Eigen::Index>(expected.size()));
  for (const auto& e : expected) {
    double best = kInf;
    for (Eigen::Index i = 0; i < actual.cols(); ++i)
      best = std::min(best, (actual.col(i) - e).norm());
    EXPECT_LT(best, tol) << "missing vertex " << e.transpose();
  }
}

// Every expected row (g, h) is a row of H.
inline void ExpectHasRow(const HRep& H, const Eigen::Vector3d& g, double h, double tol) {
  bool found = false;
  for (int k = 0; k < H.rows(); ++k)
    found = found || ((H.G.row(k).transpose() - g).norm() < tol && std::abs(H.h(k) - h) < tol);
  EXPECT_TRUE(found) << "missing row " << g.transpose() << " <= " << h;
}

// H and V agree: unit rows, every vertex inside every row, every row tight on `min_tight`
// vertices; for a solid, each face loop is tight on its row.
inline void ExpectConsistent(const Polytope& p, int min_tight = 3) {
  ASSERT_TRUE(p.ok());
  const double tol = 1e-9 * Scale(p.vertices);
  for (int k = 0; k < p.H.rows(); ++k) {
    EXPECT_NEAR(p.H.G.row(k).norm(), 1.0, 1e-12);
    const Eigen::VectorXd s = p.vertices.transpose() * p.H.G.row(k).transpose();
    EXPECT_LE(s.maxCoeff() - p.H.h(k), tol) << "row " << k;
    int tight = 0;
    for (Eigen::Index i = 0; i < s.size(); ++i)
      if (std::abs(s(i) - p.H.h(k)) <= tol) ++tight;
    EXPECT_GE(tight, std::min(min_tight, p.num_vertices())) << "row " << k;
  }
  if (p.dimension == 3) {
    ASSERT_EQ(p.faces.size(), static_cast<std::size_t>(p.H.rows()));
    for (std::size_t f = 0; f < p.faces.size(); ++f) {
      EXPECT_GE(p.faces[f].size(), 3u);
      for (int i : p.faces[f])
        EXPECT_NEAR(p.H.G.row(static_cast<Eigen::Index>(f)).dot(p.vertices.col(i)),
                    p.H.h(static_cast<Eigen::Index>(f)), tol);
    }
  }
}

inline std::vector<Eigen::Vector3d> Corners(const Eigen::Matrix3Xd& C, const Eigen::Vector3d& d,
                                            const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const Eigen::Matrix3Xd m = BoxImageCorners(C, d, lo, hi);
  std::vector<Eigen::Vector3d> out;
  for (Eigen::Index i = 0; i < m.cols(); ++i) out.push_back(m.col(i));
  return out;
}

}  // namespace ukemi::polytopes::testing
