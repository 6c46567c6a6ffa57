#pragma once
// The 2-D convex hull by Andrew's monotone chain, on indices: the support polygon of fall
// detection (§1.3.2) and the flat polytopes (a polygon in its plane) both take theirs from it.
#include <Eigen/Core>
#include <vector>

namespace ukemi::geometry {

/// The convex hull of 2-D points by Andrew's monotone chain: indices into `points`,
/// counter-clockwise, starting from the lowest-x (then lowest-y) point, each vertex once. The
/// points are sorted lexicographically (indices, by std::sort), then the lower and the upper
/// chain are built, popping the middle point of every turn o → a → b whose cross product
/// (a − o) × (b − o) is ≤ area_tolerance + distance_tolerance · |b − o| (right turns, and
/// straight or nearly straight ones: collinear points are dropped). Duplicates are not merged.
/// Fewer than 2 points: their indices; all collinear: the two ends.
std::vector<int> MonotoneChain(const std::vector<Eigen::Vector2d>& points, double area_tolerance,
                               double distance_tolerance);

}  // namespace ukemi::geometry
