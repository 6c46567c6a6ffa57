#pragma once
// Small fixtures of the fall controller's tests, with a World or with the kinematic model: a
// servo command holding a posture, and the raised crate of the landing tests.
#include <Eigen/Core>

#include "engine/world/control_hook.h"
#include "engine/world/world_spec.h"

namespace ukemi::test {

/// A command holding `s`'s posture (K 100, B 10).
inline ServoCommand Holding(const SensorReadings& s) {
  ServoCommand cmd;
  cmd.q_ref = s.q;
  cmd.qd_ref = Eigen::VectorXd::Zero(s.q.size());
  cmd.K = Eigen::VectorXd::Constant(s.q.size(), 100);
  cmd.B = Eigen::VectorXd::Constant(s.q.size(), 10);
  return cmd;
}

/// A crate whose top, 0.45 m high, lies under both of hrp4like's shoulders' MPIPs in a front
/// fall from the origin.
inline SurfaceSpec RaisedCrate() {
  SurfaceSpec box;
  box.name = "crate";
  box.kind = SurfaceKind::kBox;
  box.position = Eigen::Vector3d(1.2, 0, 0.225);
  box.size = Eigen::Vector3d(0.8, 1.2, 0.45);
  return box;
}

}  // namespace ukemi::test
