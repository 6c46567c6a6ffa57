// Braking before a limit (wbc::WbcSettings::braking, `limits brake on`) on one joint: I = 0.5,
// τ̄ = 100, no bias, limits ±3, |q̇| ≤ 10, ΔT = 5 ms, the damped band 0.1 / 0.02 rad. Braking at
// ā = ½ τ̄ / I = 100 rad/s² must stop the joint at the band's edge, 0.1 rad before the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "controller/qp/qp.h"
#include "controller/tasks/tasks.h"
#include "controller/wbc/whole_body_qp.h"
#include "tests/common/one_joint_model.h"

namespace ukemi::wbc {
namespace {

using test::OneJointModel;

struct Bounds {
  double lower, upper;
};

Bounds Build(double q, double qd, bool braking, qp::QpResult* solved = nullptr) {
  const OneJointModel m(0.5, 0.0, q, qd, 100);
  tasks::PostureTask toward(m, Eigen::VectorXd::Constant(1, -5));  // Drives past the limit.
  toward.stiffness = 100;
  WbcSettings s;
  s.braking = braking;
  const WbcProblem p = WholeBodyQp(s).Build(m, {&toward}, {}, {});
  if (solved) *solved = qp::MakeQpSolver("goldfarb_idnani")->Solve(p.qp);
  return {p.qp.x_lower(0), p.qp.x_upper(0)};
}

TEST(WbcBraking, FarFromTheLimitNothingChanges) {
  // 1 rad left at 5 rad/s: √(2ā(1 − 0.1 − ΔT·5)) = 13.2 rad/s, above the velocity limit.
  const Bounds plain = Build(-2.0, -5, false), braking = Build(-2.0, -5, true);
  EXPECT_EQ(plain.lower, braking.lower);
  EXPECT_EQ(plain.upper, braking.upper);
  EXPECT_NEAR(plain.lower, (-10 + 5) / 0.005, 1e-9);
}

TEST(WbcBraking, OutsideTheBandTheSpeedTowardTheLimitIsWhatBrakingStops) {
  // 0.3 rad left, outside the band: the damped band does not bound it; braking allows at most
  // √(2·100·(0.3 − 0.1 − 0.025)) = √35 rad/s toward the limit after this period.
  const Bounds plain = Build(-2.7, -5, false), braking = Build(-2.7, -5, true);
  EXPECT_NEAR(plain.lower, (-10 + 5) / 0.005, 1e-9);
  EXPECT_NEAR(braking.lower, (-std::sqrt(35.0) + 5) / 0.005, 1e-9);
  EXPECT_EQ(plain.upper, braking.upper);
  // The other way the upper limit is 5.7 rad away: no bound from it.
  EXPECT_NEAR(braking.upper, (10 + 5) / 0.005, 1e-9);
}

TEST(WbcBraking, AJointTooFastIsAskedForItsTorqueHeadroomNotMore) {
  // 0.05 rad left at 8 rad/s, inside the band: the band asks q̈ ≥ (−0.1875 + 8)/ΔT = 1562.5,
  // τ = I q̈ = 781 N·m > τ̄, and the QP has no point. Braking asks 2ā = 200 rad/s² (τ = τ̄).
  qp::QpResult plain_r, braking_r;
  const Bounds plain = Build(-2.95, -8, false, &plain_r);
  const Bounds braking = Build(-2.95, -8, true, &braking_r);
  EXPECT_NEAR(plain.lower, (-0.5 * 0.03 / 0.08 + 8) / 0.005, 1e-9);
  EXPECT_FALSE(plain_r.ok()) << qp::ToString(plain_r.status);
  EXPECT_NEAR(braking.lower, 200, 1e-9);
  ASSERT_TRUE(braking_r.ok()) << qp::ToString(braking_r.status);
  EXPECT_NEAR(braking_r.x(0), 200, 1e-6) << "the task drives toward the limit: it brakes at 2ā";
}

TEST(WbcBraking, InsideTheBandNoApproachMovingAwayIsFree) {
  // Braking stops a joint at the band's edge: 0.05 rad from the limit it may not approach it at
  // all (the band alone allows ξ(d − d_s)/(d_i − d_s) = 0.1875 rad/s). Moving away at 8 rad/s,
  // nothing holds it back (the upper limit is 5.95 rad away).
  const Bounds plain = Build(-2.95, 8, false), braking = Build(-2.95, 8, true);
  EXPECT_NEAR(plain.lower, (-0.1875 - 8) / 0.005, 1e-9);
  EXPECT_NEAR(braking.lower, (0 - 8) / 0.005, 1e-9);
  EXPECT_EQ(plain.upper, braking.upper);
  EXPECT_NEAR(braking.upper, (10 - 8) / 0.005, 1e-9);
}

}  // namespace
}  // namespace ukemi::wbc
