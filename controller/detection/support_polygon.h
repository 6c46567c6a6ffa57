#pragma once
// The support polygon (§1.3.2: "the convex hull of the soles"): the 2-D convex hull of the
// support points projected along gravity, and the signed distance of a point to it.
#include <Eigen/Core>
#include <vector>

#include "controller/detection/fall_signals.h"

namespace ukemi::detection {

/// Convex hull of 2-D points by Andrew's monotone chain, counter-clockwise, starting from the
/// lowest-x (then lowest-y) point, without duplicate or collinear vertices (within `tol`).
/// 0, 1 or 2 vertices when the points are empty, coincident or collinear.
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points, double tol = 1e-9);

class SupportPolygon {
 public:
  SupportPolygon() = default;
  /// The hull of 2-D points (coordinates of a HorizontalFrame).
  explicit SupportPolygon(const std::vector<Eigen::Vector2d>& points);
  /// The hull of world points projected along gravity on `frame`'s plane.
  SupportPolygon(const std::vector<Eigen::Vector3d>& points_W, const HorizontalFrame& frame);

  /// Counter-clockwise hull vertices: 0 (no support), 1 (a point), 2 (a segment) or ≥ 3.
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  bool empty() const { return vertices_.empty(); }

  /// Signed distance [m] of a 2-D point to the polygon: positive outside (distance to the
  /// boundary), negative inside (minus the distance to the nearest edge). Degenerate
  /// polygons have no inside: the distance to the point or to the segment (≥ 0).
  /// +infinity when empty.
  double SignedDistance(const Eigen::Vector2d& p) const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
};

/// Distance from p to the segment [a, b] (a point if a == b).
double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b);

}  // namespace ukemi::detection
