// The whole FallController on hrp4like's kinematics (no Simbody), on hand-built sensor readings:
// standing → falling → impact → rest, the stages' events in order.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "controller/fall/environment.h"
#include "controller/fall/fall_controller.h"
#include "tests/common/kinematic_hrp4like.h"

namespace ukemi::fall {
namespace {

TEST(FallControllerStages, StandingFallingImpactRestOnAKinematicModel) {
  const auto model = test::StandingHrp4like();
  const std::vector<std::string> bodies = {"L_foot", "R_foot", "L_hand", "R_hand"};
  FallControllerConfig config;
  config.compliance.gains = GainStrategy::kZero;
  FallController c(config, test::Hrp4likeFallRobot(*model), PlanarSurfaces({SurfaceSpec{}}),
                   *model);
  SensorReadings s = test::Readings(*model);
  s.contact_bodies = &bodies;
  ContactSample feet[2];
  for (int k = 0; k < 2; ++k) {
    feet[k].contact_body = k;
    feet[k].point_W = model->PointPosition(k == 0 ? "L_sole" : "R_sole", Eigen::Vector3d::Zero());
    feet[k].normal_force = 200;
  }
  s.contacts = {feet[0], feet[1]};
  ServoCommand cmd = test::Holding(s);
  c.Tick(s, *model, cmd);
  EXPECT_EQ(c.phase(), "standing");
  EXPECT_EQ(cmd.q_ref, s.q);
  EXPECT_EQ(c.hand_task(0), nullptr);
  // The IMU pitched 20° forward: detected, and the falling tick runs (QP, references).
  s.t = 0.005;
  s.imu_pose.R = Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  s.com_velocity = Eigen::Vector3d(0.5, 0, 0);
  c.Tick(s, *model, cmd);
  EXPECT_EQ(c.phase(), "falling");
  ASSERT_NE(c.hand_task(0), nullptr);
  EXPECT_TRUE(cmd.q_ref.allFinite());
  EXPECT_NE(cmd.q_ref, s.q);  // The QP's accelerations integrated in.
  // Both hands land: the impact; zero gains on their arms.
  s.t = 0.010;
  const FallRobot robot = test::Hrp4likeFallRobot(*model);  // Outlives the limbs read from it.
  for (int k = 0; k < 2; ++k) {
    const Limb& hand = robot.limb(k == 0 ? "left_hand" : "right_hand");
    ContactSample h;
    h.contact_body = 2 + k;
    h.point_W = model->PointPosition(hand.frame, hand.point);
    h.normal_force = 80;
    s.contacts.push_back(h);
  }
  c.Tick(s, *model, cmd);
  EXPECT_EQ(c.phase(), "impact");
  EXPECT_EQ(cmd.qd_ref, Eigen::VectorXd::Zero(s.q.size()));
  // At rest for 0.1 s: the rest stage.
  s.com_velocity.setZero();
  for (s.t = 0.015; s.t < 0.13; s.t += 0.005) c.Tick(s, *model, cmd);
  EXPECT_EQ(c.phase(), "rest");
  EXPECT_TRUE(cmd.K.allFinite());
  ControllerLog log;
  c.Finish(log);
  EXPECT_EQ(log.fall_type, "front");
  EXPECT_EQ(log.landings.size(), 2u);
  std::vector<std::string> kinds;
  for (const ControllerLog::Event& e : log.events) kinds.push_back(e.what.substr(0, 12));
  ASSERT_GE(kinds.size(), 4u);
  EXPECT_EQ(kinds.front(), "fall detecte");
  EXPECT_EQ(log.events.back().what,
            "at rest: the standard QP resumes, gains ramp back to the default set");
  EXPECT_EQ(log.qp_failures, 0);
  EXPECT_EQ(log.series_names.size(), 5u);
  EXPECT_EQ(log.values.size(), log.tick_t.size() * log.series_names.size());
}

}  // namespace
}  // namespace ukemi::fall
