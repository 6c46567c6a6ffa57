#pragma once
// Hand-made contact-force sets for the preview's tests and benchmarks (controller/preview): random
// V-representations in a box, and the octahedron |F_x| + |F_y| + |F_z − a| ≤ a as 8 halfspaces.
#include <Eigen/Core>
#include <random>

namespace ukemi::test {

/// `count` points uniform in the box [lo, hi] (a V-representation need not be minimal).
inline Eigen::Matrix3Xd BoxPoints(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int count,
                                  std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::Matrix3Xd v(3, count);
  for (int i = 0; i < count; ++i)
    for (int a = 0; a < 3; ++a) v(a, i) = lo[a] + (hi[a] - lo[a]) * u(rng);
  return v;
}

/// |F_x| + |F_y| + |F_z − a| ≤ a: an octahedron standing on F = 0, as G F ≤ h (8 rows).
inline void Octahedron(double a, Eigen::MatrixXd& G, Eigen::VectorXd& h) {
  G.resize(8, 3);
  h.resize(8);
  int r = 0;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) {
        G.row(r) << sx, sy, sz;
        h[r] = a + a * sz;
        ++r;
      }
}

}  // namespace ukemi::test
