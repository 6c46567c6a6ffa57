#pragma once
// A deliberately naive fall controller: hold the posture until the torso tilts past a
// threshold, then bend hips, knees and ankles into a crouch (lowering the CoM before impact)
// with softer servos.
#include <ukemi/ukemi.h>

#include <string>
#include <vector>

class CrouchOnTilt : public ukemi::ControlHook {
 public:
  /// `tilt_threshold_rad`: angle between the IMU's z axis and the vertical that triggers the
  /// crouch (the scenario's `controller detect tilt > A`).
  CrouchOnTilt(const ukemi::RobotModel& model, double tilt_threshold_rad);

  void Tick(const ukemi::SensorReadings& sensors, const ukemi::RobotModel& model,
            ukemi::ServoCommand& cmd) override;
  std::string phase() const override { return crouching_ ? "falling" : "standing"; }

 private:
  struct Target {
    int joint;     ///< Index in the model's joint order.
    double q_ref;  ///< Crouch angle [rad], within the joint's limits.
  };
  double tilt_threshold_rad_;
  std::vector<Target> crouch_;
  bool crouching_ = false;
};
