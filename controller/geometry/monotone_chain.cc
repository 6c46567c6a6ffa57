#include "controller/geometry/monotone_chain.h"

#include <algorithm>
#include <cstddef>
#include <numeric>

namespace ukemi::geometry {

std::vector<int> MonotoneChain(const std::vector<Eigen::Vector2d>& points, double area_tolerance,
                               double distance_tolerance) {
  std::vector<int> idx(points.size());
  std::iota(idx.begin(), idx.end(), 0);
  if (idx.size() < 2) return idx;
  const auto at = [&](int i) -> const Eigen::Vector2d& {
    return points[static_cast<std::size_t>(i)];
  };
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return at(a).x() < at(b).x() || (at(a).x() == at(b).x() && at(a).y() < at(b).y());
  });
  // Pop the middle point of o → a → b unless it turns counter-clockwise by more than the
  // tolerance.
  const auto pop = [&](int o, int a, int b) {
    const Eigen::Vector2d oa = at(a) - at(o), ob = at(b) - at(o);
    return oa.x() * ob.y() - oa.y() * ob.x() <= area_tolerance + distance_tolerance * ob.norm();
  };
  std::vector<int> hull(2 * idx.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    while (k >= 2 && pop(hull[k - 2], hull[k - 1], idx[i])) --k;
    hull[k++] = idx[i];
  }
  for (std::size_t i = idx.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && pop(hull[k - 2], hull[k - 1], idx[i])) --k;
    hull[k++] = idx[i];
  }
  hull.resize(k - 1);  // The last point is the first.
  return hull;
}

}  // namespace ukemi::geometry
