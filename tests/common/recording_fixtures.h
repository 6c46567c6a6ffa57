#pragma once
// Hand-built recordings with analytically known metrics, for the expectation and report tests.
#include <cmath>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "engine/world/recording.h"

namespace ukemi::testing {

/// A recording of `n` samples every `dt` seconds with two joints (efforts 100 and 0 N·m) and two
/// contact bodies (r_sole, l_sole); everything is at rest standing (IMU +9.81 z).
inline Recording MakeRecording(size_t n = 1001, double dt = 0.001) {
  Recording r;
  r.joint_names = {"R_KNEE_P", "L_KNEE_P"};
  r.joint_effort = {100.0, 0.0};
  r.body_names = {"BODY", "R_ANKLE_R_LINK", "L_ANKLE_R_LINK"};
  r.contact_bodies = {"R_ANKLE_R_LINK", "L_ANKLE_R_LINK"};
  for (size_t s = 0; s < n; ++s) {
    r.t.push_back(static_cast<double>(s) * dt);
    r.phase.push_back("standing");
    Pose base;
    base.p = Eigen::Vector3d(0, 0, 0.79);
    r.base.push_back(base);
    r.com.push_back(Eigen::Vector3d(0, 0, 0.7));
    r.com_velocity.push_back(Eigen::Vector3d::Zero());
    r.linear_momentum.push_back(Eigen::Vector3d::Zero());
    r.angular_momentum.push_back(Eigen::Vector3d::Zero());
    r.imu_specific_force.push_back(Eigen::Vector3d(0, 0, 9.81));
    r.imu_angular_velocity.push_back(Eigen::Vector3d::Zero());
    for (size_t j = 0; j < 2; ++j) {
      r.q.push_back(0.5);
      r.qd.push_back(0.0);
      r.tau.push_back(10.0);
      r.K.push_back(1000.0);
      r.B.push_back(10.0);
    }
    r.contact_normal_force.push_back(190.0);
    r.contact_normal_force.push_back(190.0);
  }
  r.complete = true;
  r.wall_time_s = 0.1;
  r.control_ticks = 200;
  return r;
}

/// A scenario with one expectation of `kind` at line `line` of "scenes/test.fall".
inline Scenario MakeScenario(ExpectationKind kind, double limit = 0, double limit2 = 0,
                             std::string unit = "", std::vector<std::string> bodies = {},
                             int line = 7, std::string text = "test expectation") {
  Scenario s;
  s.name = "test scenario";
  s.file = "scenes/test.fall";
  s.world.sim.record_period_s = 0.001;
  ExpectationSpec e;
  e.kind = kind;
  e.text = std::move(text);
  e.where.file = s.file;
  e.where.line = line;
  e.limit = limit;
  e.limit2 = limit2;
  e.unit = std::move(unit);
  e.bodies = std::move(bodies);
  s.expectations.push_back(e);
  return s;
}

}  // namespace ukemi::testing
