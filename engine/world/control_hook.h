#pragma once
// The fixed-period seam between the simulated world and a controller: every control period the
// world hands the controller what the robot's sensors read and takes back servo commands.
// No Simbody types: controllers are tested without building a world.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"

namespace ukemi {

class RobotModel;

/// What the sensors read at a control tick. Joint vectors are in RobotModel joint order.
struct SensorReadings {
  double t = 0;
  Eigen::VectorXd q, qd;             ///< Encoders.
  Eigen::Vector3d imu_specific_force = Eigen::Vector3d::Zero();  ///< IMU frame [m/s²].
  Eigen::Vector3d imu_angular_velocity = Eigen::Vector3d::Zero();  ///< IMU frame [rad/s].
  Pose imu_pose;  ///< X_W(IMU) (an estimator's output; ground truth here).
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_velocity = Eigen::Vector3d::Zero();
  Eigen::VectorXd contact_normal_force;  ///< Per Recording::contact_bodies entry [N].
  std::vector<ContactSample> contacts;   ///< Every active contact: point, normal, force.
  /// Names of the bodies ContactSample::contact_body indexes (Recording::contact_bodies).
  const std::vector<std::string>* contact_bodies = nullptr;
};

/// Servo commands for the next control period (one entry per joint).
struct ServoCommand {
  Eigen::VectorXd q_ref, qd_ref, K, B;
};

/// A controller called by World every control period.
class ControlHook {
 public:
  virtual ~ControlHook() = default;
  /// `model` is updated to the current state before the call. Must not throw for a failed
  /// solve: keep the previous command and report it through phase()/the run log instead.
  virtual void Tick(const SensorReadings& sensors, const RobotModel& model, ServoCommand& cmd) = 0;
  /// A short phase name for the recorder ("standing", "falling", "impact", "rest", ...).
  virtual std::string phase() const { return "standing"; }
  /// Called once at the end of the run (complete or not): the controller's own report.
  virtual void Finish(ControllerLog& /*log*/) {}
};

}  // namespace ukemi
