#pragma once
// The point of a 2-D segment closest to a point: the support polygon's distances (detection/)
// and the landing point brought into a safe polygon (landing/). The closest points of two 3-D
// segments: the self-collision capsules (wbc/, robot/).
#include <Eigen/Core>

namespace ukemi::geometry {

/// The point of the segment [a, b] closest to p: a + t (b − a), t = (p − a)·(b − a)/|b − a|²
/// clamped to [0, 1]; `a` when a == b.
Eigen::Vector2d ClosestPointOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                      const Eigen::Vector2d& p);

/// The closest points of segments p1–q1 and p2–q2: p1 + s (q1 − p1) and p2 + t (q2 − p2), s and
/// t in [0, 1] (the clamped solution; s = t = 0 for two points).
void ClosestOnSegments(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                       const Eigen::Vector3d& p2, const Eigen::Vector3d& q2, double& s, double& t);

}  // namespace ukemi::geometry
