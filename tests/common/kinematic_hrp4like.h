#pragma once
// hrp4like as a KinematicRobotModel (no Simbody) for the fall controller's stage tests: the
// half-sitting posture, standing on the ground (its lowest collision sphere touching z = 0), at
// rest; its fall_controller.txt read against that model; sensor readings and a servo command
// that match it.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>

#include "controller/robot/fall_robot.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/control_hook.h"
#include "tests/common/controller_fixtures.h"
#include "tests/common/kinematic_robot_model.h"
#include "tests/common/test_paths.h"

namespace ukemi::test {

/// hrp4like's URDF, with its half-sitting posture as a joint vector of `model`'s order.
inline RobotDescription Hrp4likeDescription() { return LoadUrdf(Hrp4likeUrdf()); }

inline Eigen::VectorXd HalfSitting(const RobotModel& model, const RobotDescription& robot) {
  const auto posture = LoadPosture(SourceDir() + "/robots/hrp4like/half_sitting.txt", robot);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_joints());
  for (int j = 0; j < model.num_joints(); ++j) {
    const auto it = posture.find(model.joint_names()[static_cast<size_t>(j)]);
    if (it != posture.end()) q(j) = it->second;
  }
  return q;
}

/// The model standing at rest in half-sitting, the base upright above the origin.
inline std::unique_ptr<KinematicRobotModel> StandingHrp4like() {
  auto model = std::make_unique<KinematicRobotModel>(Hrp4likeDescription());
  const Eigen::VectorXd q = HalfSitting(*model, model->description());
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model->nv());
  model->SetState(Pose{}, q, v);
  double lowest = INFINITY;
  for (size_t b = 0; b < model->description().bodies.size(); ++b)
    for (const CollisionSphere& s : model->description().bodies[b].collisions) {
      const FrameId f = model->FindFrame(model->description().bodies[b].name);
      lowest = std::min(lowest, model->CalcPointPosition(f, s.p_BS).z() - s.radius);
    }
  Pose base;
  base.p.z() = -lowest;
  model->SetState(base, q, v);
  return model;
}

inline fall::FallRobot Hrp4likeFallRobot(const RobotModel& model) {
  return fall::ReadFallRobot(SourceDir() + "/robots/hrp4like/fall_controller.txt", model);
}

/// `model`'s state as sensor readings (upright IMU, no contacts listed).
inline SensorReadings Readings(const RobotModel& model, double t = 0) {
  SensorReadings s;
  s.t = t;
  s.q = model.joint_q();
  s.qd = model.joint_qd();
  s.com = model.Com();
  s.imu_specific_force = Eigen::Vector3d(0, 0, 9.81);
  return s;
}

}  // namespace ukemi::test
