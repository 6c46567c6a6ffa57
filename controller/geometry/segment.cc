#include "controller/geometry/segment.h"

#include <algorithm>

namespace ukemi::geometry {

Eigen::Vector2d ClosestPointOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                      const Eigen::Vector2d& p) {
  const Eigen::Vector2d e = b - a;
  const double l2 = e.squaredNorm();
  if (l2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(e) / l2, 0.0, 1.0);
  return a + t * e;
}

}  // namespace ukemi::geometry
