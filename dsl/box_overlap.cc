#include "dsl/box_overlap.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace ukemi {

double BoxOverlapDepth(const SurfaceSpec& a, const SurfaceSpec& b) {
  const Eigen::Vector3d d = b.position - a.position;
  const Eigen::Vector3d ha = a.size / 2, hb = b.size / 2;
  // 15 candidate axes: 3 face normals of each box and their 9 cross products.
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(a.R_WS.col(i));
  for (int i = 0; i < 3; ++i) axes.push_back(b.R_WS.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = a.R_WS.col(i).cross(b.R_WS.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  double depth = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& n : axes) {
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += ha[i] * std::abs(a.R_WS.col(i).dot(n));
      rb += hb[i] * std::abs(b.R_WS.col(i).dot(n));
    }
    depth = std::min(depth, ra + rb - std::abs(d.dot(n)));
  }
  return depth;
}

}  // namespace ukemi
