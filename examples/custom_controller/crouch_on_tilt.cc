#include "crouch_on_tilt.h"

#include <algorithm>
#include <cmath>

namespace {

/// Crouch angles by joint-name suffix (hrp4like / HRP-4 naming) [rad].
constexpr struct {
  const char* suffix;
  double q;
} kCrouch[] = {{"HIP_P", -1.0}, {"KNEE_P", 1.6}, {"ANKLE_P", -0.6}};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

CrouchOnTilt::CrouchOnTilt(const ukemi::RobotModel& model, double tilt_threshold_rad)
    : tilt_threshold_rad_(tilt_threshold_rad) {
  const std::vector<std::string>& names = model.joint_names();
  for (int j = 0; j < model.num_joints(); ++j)
    for (const auto& c : kCrouch)
      if (EndsWith(names[static_cast<size_t>(j)], c.suffix))
        crouch_.push_back({j, std::clamp(c.q, model.joint_lower()(j), model.joint_upper()(j))});
}

void CrouchOnTilt::Tick(const ukemi::SensorReadings& sensors, const ukemi::RobotModel& /*model*/,
                        ukemi::ServoCommand& cmd) {
  // The IMU's z axis in the world: the third column of R_W(IMU).
  const double tilt = std::acos(std::clamp(sensors.imu_pose.R(2, 2), -1.0, 1.0));
  if (crouching_ || tilt <= tilt_threshold_rad_) return;  // cmd keeps the previous command
  crouching_ = true;
  for (const Target& t : crouch_) cmd.q_ref(t.joint) = t.q_ref;
  cmd.qd_ref.setZero();
  cmd.K *= 0.3;  // Softer servos: a crouch, not a rigid fold.
  cmd.B *= std::sqrt(0.3);
}
