// The bumpless return to the stable gains at rest (§3.5.2, controller/fall/gain_ramp.h).
#include "controller/fall/gain_ramp.h"

#include <gtest/gtest.h>

namespace ukemi::fall {
namespace {

ServoCommand Command(Eigen::VectorXd q_ref, Eigen::VectorXd K, Eigen::VectorXd B) {
  ServoCommand c;
  c.qd_ref = Eigen::VectorXd::Zero(q_ref.size());
  c.q_ref = std::move(q_ref);
  c.K = std::move(K);
  c.B = std::move(B);
  return c;
}

TEST(GainRamp, KeepsTheHeldTorqueWhileTheGainsBlendToTheGoal) {
  // Joint 0 compliant (K 50) holding 5 N·m with a 0.1 rad static error, joint 1 stiff already,
  // joint 2 at K = 0 (no torque to keep); all go to K 1000, B 20 over 0.5 s.
  const Eigen::Vector3d q(0.2, -0.4, 1.0);
  const ServoCommand at_rest = Command(Eigen::Vector3d(0.3, -0.41, 0.7),
                                       Eigen::Vector3d(50, 1000, 0), Eigen::Vector3d(1, 20, 0));
  GainRamp ramp;
  EXPECT_FALSE(ramp.started());
  ramp.Start(2.0, at_rest, q, Eigen::Vector3d::Constant(1000), Eigen::Vector3d::Constant(20), 0.5);
  ASSERT_TRUE(ramp.started());
  const Eigen::Vector3d tau_rest = at_rest.K.cwiseProduct(at_rest.q_ref - q);
  for (double t : {2.0, 2.1, 2.25, 2.4, 2.5, 3.0}) {
    ServoCommand c = Command(q, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());  // Base: q.
    ramp.Apply(t, c);
    const double a = std::min(1.0, (t - 2.0) / 0.5);
    EXPECT_NEAR(c.K(0), 50 + a * 950, 1e-9) << t;
    EXPECT_NEAR(c.B(0), 1 + a * 19, 1e-9) << t;
    EXPECT_NEAR(c.K(2), a * 1000, 1e-9) << t;
    const Eigen::Vector3d tau = c.K.cwiseProduct(c.q_ref - q);
    EXPECT_LT((tau - tau_rest).norm(), 1e-9) << t << ": " << tau.transpose();
  }
  // At the end, the static error is what the goal gains need for the same torque.
  ServoCommand end = Command(q, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  ramp.Apply(10, end);
  EXPECT_NEAR(end.q_ref(0) - q(0), 5.0 / 1000, 1e-12);
  EXPECT_NEAR(end.q_ref(2), q(2), 1e-12);
}

TEST(GainRamp, AZeroRampSwitchesAtOnce) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
  GainRamp ramp;
  ramp.Start(1, Command(q, Eigen::VectorXd::Constant(1, 10), Eigen::VectorXd::Zero(1)), q,
             Eigen::VectorXd::Constant(1, 300), Eigen::VectorXd::Constant(1, 3), 0);
  ServoCommand c = Command(q, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  ramp.Apply(1, c);
  EXPECT_EQ(c.K(0), 300);
  EXPECT_EQ(c.B(0), 3);
  EXPECT_EQ(c.q_ref(0), 0);  // q_ref = q at rest: no torque held, no offset.
}

}  // namespace
}  // namespace ukemi::fall
