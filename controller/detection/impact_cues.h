#pragma once
// Impact detection from the robot's sensors (§3.5.1: "The detection of the impact can be
// reliable enough by combining data from force sensors, IMU acceleration and/or joint velocities
// outputs"). Three cues, any of which declares the impact:
//   - force sensors: a body that was not a support carries more than `contact_force`;
//   - IMU: the specific force changes by more than `imu_jump` within one control period;
//   - encoders: a joint velocity changes by more than `joint_velocity_jump` within one period.
// The thresholds of the last two sit above what the falling phase itself gives: measured over
// every reference scene under stiff, reshaping and tipping reach 52 m/s² and 2.2 rad/s per 5 ms
// (side_fall), and a soft impact gives as little (table: 47 m/s², 1.3 rad/s), so the force cue
// is the one that fires first in every scene; the others catch an impact on a body the force
// sensing does not cover (docs/controller.md). A threshold of +inf turns a cue off.
#include <Eigen/Core>

namespace ukemi::detection {

struct ImpactCueSettings {
  double contact_force = 1.0;        ///< [N].
  double imu_jump = 100;             ///< [m/s²] per control period.
  double joint_velocity_jump = 5.0;  ///< [rad/s] per control period.
};

enum class ImpactCue { kNone, kContact, kImu, kJointVelocity };
/// "contact", "imu", "joint velocity"; "none".
const char* ToString(ImpactCue cue);

class ImpactCues {
 public:
  explicit ImpactCues(ImpactCueSettings settings = {}) : settings_(settings) {}
  /// One control tick. `new_contact_force`: the largest normal force on a body that is not a
  /// support [N]; `specific_force`: the IMU's [m/s²]; `qd`: the joint velocities [rad/s]. The
  /// first cue that fires, in the order force, IMU, encoders (the IMU and encoder cues need a
  /// previous tick); `jump` receives the size of the cue that fired.
  ImpactCue Update(double new_contact_force, const Eigen::Vector3d& specific_force,
                   const Eigen::VectorXd& qd, double* jump = nullptr);
  const ImpactCueSettings& settings() const { return settings_; }

 private:
  ImpactCueSettings settings_;
  bool has_prev_ = false;
  Eigen::Vector3d f_prev_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd qd_prev_;
};

}  // namespace ukemi::detection
