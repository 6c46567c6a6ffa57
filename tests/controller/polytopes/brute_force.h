#pragma once
// The tests' independent reference for controller/polytopes: brute-force vertex enumeration of
// {G f ≤ h}, every feasible intersection of three independent planes, deduplicated.
#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "controller/polytopes/polytope.h"

namespace ukemi::polytopes::testing {

inline std::vector<Eigen::Vector3d> BruteForceVertices(const HRep& H, double tol) {
  std::vector<Eigen::Vector3d> out;
  for (int a = 0; a < H.rows(); ++a)
    for (int b = a + 1; b < H.rows(); ++b)
      for (int c = b + 1; c < H.rows(); ++c) {
        Eigen::Matrix3d M;
        M << H.G.row(a), H.G.row(b), H.G.row(c);
        if (std::abs(M.determinant()) < 1e-9) continue;
        const Eigen::Vector3d x =
            Eigen::FullPivLU<Eigen::Matrix3d>(M).solve(Eigen::Vector3d(H.h(a), H.h(b), H.h(c)));
        if (H.MaxViolation(x) > tol) continue;
        bool seen = false;
        for (const auto& y : out) seen = seen || (x - y).norm() < 1e3 * tol;
        if (!seen) out.push_back(x);
      }
  return out;
}

}  // namespace ukemi::polytopes::testing
