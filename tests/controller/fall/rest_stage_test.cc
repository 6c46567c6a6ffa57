// The rest stage: the rest criterion (§3.5.2) and the first rest tick's set-points and ramp.
#include "controller/fall/rest_stage.h"

#include <gtest/gtest.h>

#include "tests/common/kinematic_hrp4like.h"

namespace ukemi::fall {
namespace {

SensorReadings Moving(double t, double speed) {
  SensorReadings s;
  s.t = t;
  s.com_velocity = Eigen::Vector3d(0, speed, 0);
  return s;
}

TEST(RestStage, TheComMustStaySlowForTheHoldTime) {
  RestStage rest({});  // 1 cm/s for 0.1 s.
  EXPECT_FALSE(rest.Settled(Moving(1.000, 0.009)));
  EXPECT_FALSE(rest.Settled(Moving(1.050, 0.005)));
  EXPECT_FALSE(rest.Settled(Moving(1.080, 0.02)));  // Fast again: the count restarts.
  EXPECT_FALSE(rest.Settled(Moving(1.100, 0.001)));
  EXPECT_FALSE(rest.Settled(Moving(1.195, 0.001)));
  EXPECT_TRUE(rest.Settled(Moving(1.205, 0.001)));
  RestConfig quick;
  quick.speed = 0.05;
  quick.hold_s = 0;
  RestStage at_once(quick);
  EXPECT_FALSE(at_once.Settled(Moving(0, 0.06)));
  EXPECT_TRUE(at_once.Settled(Moving(0.005, 0.04)));
}

TEST(RestStage, TheFirstRestTickSetsTheStandardQpsTasksAndRampsTheGains) {
  const auto model = test::StandingHrp4like();
  const int n = model->num_joints();
  SensorReadings s = test::Readings(*model, 2.0);
  ServoCommand cmd = test::Holding(s);
  cmd.K.setConstant(5);  // The compliant gains at rest, holding 0.05 N·m per joint.
  cmd.B.setConstant(0.5);
  cmd.q_ref = s.q + Eigen::VectorXd::Constant(n, 0.01);
  const Eigen::VectorXd K0 = Eigen::VectorXd::Constant(n, 500),
                        B0 = Eigen::VectorXd::Constant(n, 20);
  tasks::PostureTask posture(*model, Eigen::VectorXd::Zero(n));
  tasks::ComTask com(Eigen::Vector3d::Zero());
  com.dim_weight = Eigen::Vector3d(0, 0, 1);
  ServoReferences refs{cmd.q_ref, Eigen::VectorXd::Constant(n, 0.3), {}};
  RestStage rest({});
  ControllerLog log;
  EXPECT_FALSE(rest.started());
  const auto tasks = rest.Tick(s, *model, K0, B0, posture, com, refs, cmd, log);
  ASSERT_TRUE(rest.started());
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_EQ(tasks[0], &posture);
  EXPECT_EQ(tasks[1], &com);
  EXPECT_EQ(refs.q_ref, s.q);  // The configuration at rest, at rest.
  EXPECT_EQ(refs.qd_ref, Eigen::VectorXd::Zero(n));
  EXPECT_EQ(posture.target(), s.q);
  EXPECT_EQ(posture.weight, 100);
  EXPECT_EQ(com.weight, 10);
  EXPECT_EQ(com.dim_weight.size(), 0);  // All three axes.
  ASSERT_EQ(log.events.size(), 1u);
  // Halfway through the 0.5 s ramp: the gains half-way, the held torque unchanged.
  ServoCommand later = cmd;
  later.q_ref = s.q;
  rest.Ramp(2.25, later);
  EXPECT_NEAR(later.K(0), 0.5 * (5 + 500), 1e-12);
  EXPECT_NEAR(later.B(0), 0.5 * (0.5 + 20), 1e-12);
  EXPECT_NEAR(later.K(0) * (later.q_ref(0) - s.q(0)), 5 * 0.01, 1e-12);
  // A second tick keeps the set-points.
  posture.set_target(Eigen::VectorXd::Zero(n));
  rest.Tick(s, *model, K0, B0, posture, com, refs, cmd, log);
  EXPECT_EQ(posture.target(), Eigen::VectorXd::Zero(n));
  EXPECT_EQ(log.events.size(), 1u);
}

}  // namespace
}  // namespace ukemi::fall
