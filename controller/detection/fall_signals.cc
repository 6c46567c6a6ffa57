#include "controller/detection/fall_signals.h"

#include <Eigen/Geometry>

namespace ukemi::detection {

HorizontalFrame HorizontalFrame::FromGravity(const Eigen::Vector3d& gravity_W) {
  HorizontalFrame f;
  const double g = gravity_W.norm();
  if (!(g > 1e-12)) {  // no gravity (or NaN): keep the world z-up frame
    f.g = 0.0;
    return f;
  }
  f.g = g;
  f.up = -gravity_W / g;
  // e1: world x projected on the plane, else world y (gravity along x).
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - f.up.x() * f.up;
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitY() - f.up.y() * f.up;
  f.e1 = e1.normalized();
  f.e2 = f.up.cross(f.e1);
  return f;
}

}  // namespace ukemi::detection
