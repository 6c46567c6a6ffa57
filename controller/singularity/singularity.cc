#include "controller/singularity/singularity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ukemi::singularity {

namespace {
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
}

double ForceFraction(double angle_deg) { return std::sin(angle_deg / kRadToDeg); }

LimbSingularity LimbSingularityAngle(const Eigen::Vector3d& contact,
                                     const Eigen::Vector3d& force_direction,
                                     const std::vector<Eigen::Vector3d>& joint_origins,
                                     double coincide_tolerance) {
  LimbSingularity out;
  const double fn = force_direction.norm();
  if (!(fn > 1e-12) || !force_direction.allFinite() || !contact.allFinite()) return out;
  const Eigen::Vector3d f = force_direction / fn;
  Eigen::Vector3d last = contact;
  for (std::size_t k = 0; k < joint_origins.size(); ++k) {
    const Eigen::Vector3d& p = joint_origins[k];
    if (!p.allFinite()) return LimbSingularity{};
    const Eigen::Vector3d d = p - last;
    const double len = d.norm();
    if (len < coincide_tolerance) continue;  // Same origin as the previous kept point.
    // Def. 1: angle between the line (previous kept point → this joint) and the force line.
    const double c = std::min(1.0, std::abs(d.dot(f)) / len);
    const double angle = std::acos(c) * kRadToDeg;
    out.line_angles_deg.push_back(angle);
    out.kept_joints.push_back(static_cast<int>(k));
    if (!out.valid || angle < out.angle_deg) {
      out.angle_deg = angle;
      out.argmin = static_cast<int>(out.line_angles_deg.size()) - 1;
    }
    out.valid = true;
    last = p;
  }
  return out;
}

LoopSingularity ClosedLoopSingularityAngle(const std::vector<Eigen::MatrixXd>& jacobians,
                                           const std::vector<Eigen::Vector3d>& forces,
                                           const std::vector<int>& motors, double zero_tolerance) {
  LoopSingularity out;
  if (jacobians.size() != forces.size() || jacobians.empty()) return out;
  const Eigen::Index nv = jacobians[0].cols();
  for (const auto& J : jacobians) {
    if (J.rows() != 3 || J.cols() != nv) return out;
  }
  out.torques.assign(motors.size(), 0.0);
  out.angles_deg.assign(motors.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < motors.size(); ++k) {
    const int m = motors[k];
    if (m < 0 || m >= nv) continue;
    double tau = 0.0, denom = 0.0;
    bool any_column = false;
    for (std::size_t i = 0; i < jacobians.size(); ++i) {
      const Eigen::Vector3d col = jacobians[i].col(m);
      tau += col.dot(forces[i]);  // Eq. 2.1: (Σ_i J_iᵀ F_i) · S_M.
      const double cn = col.norm();
      if (cn > zero_tolerance) any_column = true;
      denom += cn * forces[i].norm();
    }
    out.torques[k] = tau;
    if (!any_column || !(denom > zero_tolerance)) continue;  // Motor not in the loop.
    const double angle = std::asin(std::min(1.0, std::abs(tau) / denom)) * kRadToDeg;
    out.angles_deg[k] = angle;
    if (!out.valid || angle < out.angle_deg) {
      out.angle_deg = angle;
      out.argmin = m;
    }
    out.valid = true;
  }
  return out;
}

}  // namespace ukemi::singularity
