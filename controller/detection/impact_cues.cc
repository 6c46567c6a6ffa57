#include "controller/detection/impact_cues.h"

namespace ukemi::detection {

const char* ToString(ImpactCue cue) {
  switch (cue) {
    case ImpactCue::kNone:
      return "none";
    case ImpactCue::kContact:
      return "contact";
    case ImpactCue::kImu:
      return "imu";
    case ImpactCue::kJointVelocity:
      return "joint velocity";
  }
  return "?";
}

ImpactCue ImpactCues::Update(double new_contact_force, const Eigen::Vector3d& specific_force,
                             const Eigen::VectorXd& qd, double* jump) {
  ImpactCue cue = ImpactCue::kNone;
  double size = 0;
  if (new_contact_force > settings_.contact_force) {
    cue = ImpactCue::kContact;
    size = new_contact_force;
  } else if (has_prev_) {
    const double df = (specific_force - f_prev_).norm();
    const double dqd =
        qd.size() == qd_prev_.size() && qd.size() > 0 ? (qd - qd_prev_).cwiseAbs().maxCoeff() : 0;
    if (df > settings_.imu_jump) {
      cue = ImpactCue::kImu;
      size = df;
    } else if (dqd > settings_.joint_velocity_jump) {
      cue = ImpactCue::kJointVelocity;
      size = dqd;
    }
  }
  has_prev_ = true;
  f_prev_ = specific_force;
  qd_prev_ = qd;
  if (jump) *jump = size;
  return cue;
}

}  // namespace ukemi::detection
