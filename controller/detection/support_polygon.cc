#include "controller/detection/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controller/geometry/monotone_chain.h"
#include "controller/geometry/segment.h"

namespace ukemi::detection {

namespace {

// z of (a − o) × (b − o): > 0 when o → a → b turns counter-clockwise.
double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> points, double tol) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  // Merge coincident points (within tol).
  std::vector<Eigen::Vector2d> p;
  for (const auto& q : points) {
    if (!q.allFinite()) continue;
    if (std::none_of(p.begin(), p.end(),
                     [&](const Eigen::Vector2d& r) { return (r - q).norm() <= tol; })) {
      p.push_back(q);
    }
  }
  // The turn test is scaled by the edge length so that `tol` is a distance.
  std::vector<Eigen::Vector2d> h;
  for (int i : geometry::MonotoneChain(p, 0.0, tol)) h.push_back(p[static_cast<std::size_t>(i)]);
  return h;
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  return (p - geometry::ClosestPointOnSegment(a, b, p)).norm();
}

SupportPolygon::SupportPolygon(const std::vector<Eigen::Vector2d>& points)
    : vertices_(ConvexHull(points)) {}

SupportPolygon::SupportPolygon(const std::vector<Eigen::Vector3d>& points_W,
                               const HorizontalFrame& frame) {
  std::vector<Eigen::Vector2d> p;
  p.reserve(points_W.size());
  for (const auto& q : points_W) p.push_back(frame.Project(q));
  vertices_ = ConvexHull(std::move(p));
}

double SupportPolygon::SignedDistance(const Eigen::Vector2d& p) const {
  const std::size_t n = vertices_.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (n == 1) return (p - vertices_[0]).norm();
  if (n == 2) return DistanceToSegment(p, vertices_[0], vertices_[1]);
  double d = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d& b = vertices_[(i + 1) % n];
    d = std::min(d, DistanceToSegment(p, a, b));
    if (Cross(a, b, p) < 0.0) inside = false;  // right of a CCW edge
  }
  return inside ? -d : d;
}

}  // namespace ukemi::detection
