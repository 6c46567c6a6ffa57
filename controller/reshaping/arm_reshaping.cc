#include "controller/reshaping/arm_reshaping.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ukemi::reshaping {
namespace {

constexpr double kMinInPlane = 0.34;  // sin 20°: below it d^f is taken as along n.

/// d^f made orthogonal to n and unit; zero when there is no horizontal part.
Eigen::Vector3d Horizontal(const Eigen::Vector3d& n, const Eigen::Vector3d& d_f) {
  const Eigen::Vector3d h = d_f - d_f.dot(n) * n;
  return h.norm() < 1e-9 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(h.normalized());
}

}  // namespace

Eigen::Vector3d ArmDirection(const Eigen::Vector3d& n_in, const Eigen::Vector3d& d_f, double delta,
                             const Eigen::Vector3d& gravity) {
  const Eigen::Vector3d n = n_in.normalized();
  Eigen::Vector3d d = Horizontal(n, d_f);
  // Falling (nearly) along n, onto a wall: the plane of n and d^f is undefined; the arm turns
  // toward gravity's part along the surface (the hands below the shoulders).
  if ((d_f - d_f.dot(n) * n).norm() < kMinInPlane * d_f.norm()) d = Horizontal(n, gravity);
  if (d.isZero()) return -n;
  return -std::cos(delta) * n + std::sin(delta) * d;  // Fig. 2.4: δ from OP_g = −n toward d^f.
}

Eigen::Vector3d AimBeside(const Eigen::Vector3d& aim, const Eigen::Vector3d& shoulder_to_target,
                          const Eigen::Vector3d& lateral, double reach) {
  Eigen::Vector3d l = lateral - lateral.dot(aim) * aim;
  if (l.norm() < 1e-9 || reach <= 0) return aim;
  l.normalize();
  const double y = std::clamp(shoulder_to_target.dot(l), -0.9 * reach, 0.9 * reach);
  return (std::sqrt(reach * reach - y * y) * aim + y * l).normalized();
}

double ShoulderAngle(const Eigen::Vector3d& n_in, const Eigen::Vector3d& d_f,
                     const Eigen::Vector3d& shoulder_to_hand) {
  const Eigen::Vector3d n = n_in.normalized();
  const Eigen::Vector3d d = Horizontal(n, d_f);
  const double down = -shoulder_to_hand.dot(n), along = shoulder_to_hand.dot(d);
  // Fig. 2.4: the angle between OP_h and OP_g in the sagittal plane, signed by d^f·OP_h.
  return std::atan2(along, down);
}

BackFallShoulder SolveBackFallShoulder(const Eigen::Vector3d& shoulder, double radius,
                                       const Eigen::Vector3d& buttock, const Eigen::Vector3d& n_in,
                                       const Eigen::Vector3d& d_f, double offset) {
  const Eigen::Vector3d n = n_in.normalized();
  const Eigen::Vector3d d = Horizontal(n, d_f);
  BackFallShoulder out;
  // Eq. 2.3 in the plane (n, d) through O: P_n = O − h n + s d with h the height of O above
  // the plane through P_b^offset, and s² + h² = R².
  const Eigen::Vector3d p_offset = buttock - offset * n;  // P_b^offset
  const double h = (shoulder - p_offset).dot(n);
  if (d.isZero() || radius <= 0 || h < 0 || h > radius) return out;
  const double s = std::sqrt(radius * radius - h * h);
  out.reachable = true;
  out.p_plus = shoulder - h * n + s * d;
  out.p_minus = shoulder - h * n - s * d;
  out.delta_plus = std::atan2(s, h);
  out.delta_minus = -out.delta_plus;
  return out;
}

double ElbowFlexion(bool back_fall, double delta, double clearance, double min_flexion,
                    double max_flexion) {
  double flexion = M_PI / 2;  // Yoshikawa: w = l₁ l₂ |sin δ_e| is largest at π/2.
  if (back_fall) flexion = std::min(flexion, 2 * (std::abs(delta) - clearance));
  return std::clamp(flexion, std::min(min_flexion, max_flexion), max_flexion);
}

}  // namespace ukemi::reshaping
