#include "controller/landing/stick.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ukemi::landing {

namespace {
constexpr double kTiny = 1e-12;
}

StickModel MakeStickModel(const Eigen::Vector3d& pivot, const Eigen::Vector3d& left_shoulder,
                          const Eigen::Vector3d& right_shoulder,
                          const Eigen::Vector3d& fall_direction, const Eigen::Vector3d& gravity) {
  StickModel s;
  s.pivot = pivot;
  s.tip = 0.5 * (left_shoulder + right_shoulder);
  s.length = (s.tip - pivot).norm();  // §3.2.1: distance pivot → middle of the shoulders.
  const double g = gravity.norm();
  if (!(g > kTiny) || !fall_direction.allFinite() || !pivot.allFinite() || !s.tip.allFinite()) {
    return s;
  }
  s.up = -gravity / g;
  const Eigen::Vector3d d_h = fall_direction - fall_direction.dot(s.up) * s.up;
  const double n = d_h.norm();
  if (!(n > 1e-9 * std::max(1.0, fall_direction.norm()))) return s;
  s.fall_direction = d_h / n;
  // The stick's plane is spanned by d^f and g through the pivot; its normal is the axis.
  s.axis = s.up.cross(s.fall_direction);
  const Eigen::Vector3d r = s.tip - pivot;
  s.tilt = std::atan2(r.dot(s.fall_direction), r.dot(s.up));
  s.valid = true;
  return s;
}

Eigen::Vector3d ProjectOnPlane(const PlanarSurface& surface, const Eigen::Vector3d& p) {
  return p - surface.SignedDistance(p) * surface.normal;
}

Eigen::Vector3d FeetPivot(const Eigen::Vector3d& left_foot, const Eigen::Vector3d& right_foot,
                          const PlanarSurface& ground) {
  return ProjectOnPlane(ground, 0.5 * (left_foot + right_foot));
}

Eigen::Vector3d ShoulderCircle::PointAt(double theta) const {
  return center + radius * (std::cos(theta) * e1 + std::sin(theta) * e2);
}

ShoulderCircle ShoulderTrajectory(const StickModel& stick, const Eigen::Vector3d& shoulder) {
  ShoulderCircle c;
  c.axis = stick.axis;
  if (!stick.valid || !shoulder.allFinite()) return c;
  const Eigen::Vector3d rel = shoulder - stick.pivot;
  c.center = stick.pivot + rel.dot(stick.axis) * stick.axis;
  const Eigen::Vector3d radial = shoulder - c.center;
  c.radius = radial.norm();
  if (!(c.radius > 1e-9)) {
    c.radius = 0.0;
    return c;
  }
  c.e1 = radial / c.radius;
  // Positive rotation about the axis = the direction of the fall (see StickModel::axis).
  c.e2 = stick.axis.cross(c.e1);
  c.valid = true;
  return c;
}

}  // namespace ukemi::landing
