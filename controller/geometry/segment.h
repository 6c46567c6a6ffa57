#pragma once
// The point of a 2-D segment closest to a point: the support polygon's distances (detection/)
// and the landing point brought into a safe polygon (landing/).
#include <Eigen/Core>

namespace ukemi::geometry {

/// The point of the segment [a, b] closest to p: a + t (b − a), t = (p − a)·(b − a)/|b − a|²
/// clamped to [0, 1]; `a` when a == b.
Eigen::Vector2d ClosestPointOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                      const Eigen::Vector2d& p);

}  // namespace ukemi::geometry
