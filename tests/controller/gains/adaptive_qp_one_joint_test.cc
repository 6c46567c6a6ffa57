// The adaptive-gain QP (§3.3.2, Eq. 3.22–3.26) on one joint with a fixed base, where the answer
// has a closed form or is plain to see:
//   - the optimal K, B (interior and with B at its bound B̄);
//   - no task and no load: the gains are 0;
//   - the optional joint-limit bounds over a horizon, and the optional gain-rate term;
//   - the optional stiffness floor of a joint that could no longer stop short of a limit;
//   - the optional monotone stiffness (K ≥ K_prev, within the torque limit);
//   - torque limits that cannot hold the dynamics: a non-ok status, no throw, no NaN;
//   - bad arguments throw.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "controller/gains/adaptive_qp.h"
#include "controller/qp/qp.h"
#include "engine/model/robot_model.h"
#include "tests/common/one_joint_model.h"

namespace ukemi::gains {
namespace {

using test::OneJointModel;

// I q̈ + c = K e + B ė with a posture task (w, a* = k_p (q* − q) − k_v q̇). With w' = w + ε,
// â = w a*/w', the objective is ½w'(q̈ − â)² + w_K K² + w_B B² + const; its stationary point:
//   δ = â − q̈ = (â + c/I) / (1 + w' (e²/w_K + ė²/w_B) / 2I²),
//   K = w' δ e / (2 I w_K),  B = w' δ ė / (2 I w_B),
// interior when δe, δė ≥ 0 and within K̄, B̄, τ̄. With B at B̄: δ = (â + (c − B̄ė)/I) /
// (1 + w' e²/(2 I² w_K)) and K as above.
TEST(AdaptiveQpOneJoint, OptimalGainsMatchTheClosedForm) {
  const double I = 0.5, c = 2.0, q = 0.1, qd = -2.0, q_ref = 0.15;
  const OneJointModel m(I, c, q, qd, 100);
  tasks::PostureTask posture(m, Eigen::VectorXd::Constant(1, q_ref));
  posture.weight = 1;
  posture.stiffness = 100;
  posture.damping = 20;
  const double e = q_ref - q, ed = 0 - qd;
  const double a_star = 100 * e - 20 * qd;
  for (const std::string& backend : qp::QpBackends()) {
    for (const bool clip : {false, true}) {
      AdaptiveQpSettings s;
      s.stiffness_weight = 1e-3;
      s.damping_weight = 2e-3;
      s.regularization = 1e-6;
      if (clip) s.max_damping = 5;
      const double w = 1 + s.regularization, a_hat = a_star / w;
      double delta, K, B;
      if (!clip) {
        delta = (a_hat + c / I) /
                (1 + w * (e * e / s.stiffness_weight + ed * ed / s.damping_weight) / (2 * I * I));
        B = w * delta * ed / (2 * I * s.damping_weight);
      } else {
        B = s.max_damping;
        delta = (a_hat + (c - B * ed) / I) / (1 + w * e * e / (2 * I * I * s.stiffness_weight));
      }
      K = w * delta * e / (2 * I * s.stiffness_weight);
      ASSERT_GT(K, 0);
      ASSERT_GT(B, 0);
      const AdaptiveProblem p = AdaptiveQp(s).Build(
          m, {&posture}, {}, {0}, Eigen::VectorXd::Constant(1, q_ref), Eigen::VectorXd::Zero(1));
      const qp::QpResult r = qp::MakeQpSolver(backend)->Solve(p.qp);
      ASSERT_TRUE(r.ok()) << backend << ": " << qp::ToString(r.status);
      const AdaptiveGains a = AdaptiveQp::Decode(m, p, r.x);
      const double tol = backend == "goldfarb_idnani" ? 1e-8 : 1e-5;
      EXPECT_NEAR(a.K(0), K, tol * std::max(1.0, K)) << backend << " clip " << clip;
      EXPECT_NEAR(a.B(0), B, tol * std::max(1.0, B)) << backend << " clip " << clip;
      EXPECT_NEAR(a.qdd(0), a_hat - delta, tol * std::abs(a_hat)) << backend << " clip " << clip;
      EXPECT_NEAR(a.tau(0), K * e + B * ed, tol * std::max(1.0, K * e + B * ed)) << backend;
      EXPECT_NEAR(I * a.qdd(0) + c, a.tau(0), 1e-6) << backend << " (Eq. 3.26)";
    }
  }
}

TEST(AdaptiveQpOneJoint, NoTaskNoLoadGivesZeroGains) {
  const OneJointModel m(0.5, 0.0, 0.1, -2.0, 100);
  const AdaptiveProblem p =
      AdaptiveQp(AdaptiveQpSettings{})
          .Build(m, {}, {}, {0}, Eigen::VectorXd::Constant(1, 0.15), Eigen::VectorXd::Zero(1));
  for (const std::string& backend : qp::QpBackends()) {
    const qp::QpResult r = qp::MakeQpSolver(backend)->Solve(p.qp);
    ASSERT_TRUE(r.ok()) << backend;
    // The interior-point backend stops ~1e-5 inside the active bounds K, B ≥ 0.
    EXPECT_LE(r.x.cwiseAbs().maxCoeff(), backend == "goldfarb_idnani" ? 1e-12 : 1e-4) << backend;
  }
}

TEST(AdaptiveQpOneJoint, LimitHorizonBoundsTheAccelerationToKeepTheLimit) {
  // q = 0.1 moving at −2 rad/s toward its lower limit (OneJointModel: [−3, 3]). Over h = 0.5 s,
  // q + q̇h = −0.9, so q̈ ≥ 2(−3 + 0.9)/h² = −16.8 and q̈ ≤ 2(3 + 0.9)/h² = 31.2.
  const OneJointModel m(0.5, 0.0, 0.1, -2.0, 100);
  ASSERT_EQ(m.joint_lower()(0), -3);
  tasks::PostureTask toward(m, Eigen::VectorXd::Constant(1, -5));  // Drives past the limit.
  toward.stiffness = 100;
  const Eigen::VectorXd q_ref = Eigen::VectorXd::Constant(1, -0.5);
  AdaptiveQpSettings s;
  const auto solve = [&](const RobotModel& model, double horizon) {
    s.joint_limit_horizon = horizon;
    const AdaptiveProblem p =
        AdaptiveQp(s).Build(model, {&toward}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1));
    const qp::QpResult r = qp::MakeQpSolver("goldfarb_idnani")->Solve(p.qp);
    EXPECT_TRUE(r.ok()) << horizon << ": " << qp::ToString(r.status);
    return std::make_pair(p, AdaptiveQp::Decode(model, p, r.x));
  };
  const auto [p0, free] = solve(m, 0);
  EXPECT_EQ(p0.qp.x_lower(0), -std::numeric_limits<double>::infinity());
  EXPECT_LT(free.qdd(0), -100) << "without the bounds the task drives past the limit";
  const auto [p1, bounded] = solve(m, 0.5);
  EXPECT_NEAR(p1.qp.x_lower(0), -16.8, 1e-9);
  EXPECT_NEAR(p1.qp.x_upper(0), 31.2, 1e-9);
  EXPECT_NEAR(bounded.qdd(0), -16.8, 1e-6);
  // Nearly at the limit and still going: over h = 0.1 s the limit asks q̈ ≥ 20, more than
  // |q̈| ≤ 5 allows; the limit wins and the box stays non-empty.
  const OneJointModel at_limit(0.5, 0.0, -2.9, -2.0, 100);
  s.max_joint_acceleration = 5;
  s.joint_limit_horizon = 0.1;
  const AdaptiveProblem p2 =
      AdaptiveQp(s).Build(at_limit, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1));
  EXPECT_NEAR(p2.qp.x_lower(0), 20, 1e-9);
  EXPECT_NEAR(p2.qp.x_upper(0), 20, 1e-9);
}

TEST(AdaptiveQpOneJoint, StiffNearALimitItCannotStopShortOf) {
  // I = 0.5, τ̄ = 100, no bias: braking at ā = ½ τ̄ / I = 100 rad/s². At 5 rad/s toward the lower
  // limit (−3) the floor starts at d ≤ band + v²/2ā = 0.1 + 0.125 = 0.225 rad.
  AdaptiveQpSettings s;
  s.limit_stiffness = Eigen::VectorXd::Constant(1, 1000);
  const auto floor = [&](double q, double qd, double q_ref) {
    const OneJointModel m(0.5, 0.0, q, qd, 100);
    const AdaptiveProblem p = AdaptiveQp(s).Build(
        m, {}, {}, {0}, Eigen::VectorXd::Constant(1, q_ref), Eigen::VectorXd::Zero(1));
    return p.qp.x_lower(p.stiffness_offset());
  };
  EXPECT_EQ(floor(-2.5, -5, -2.0), 0) << "0.5 rad left: it can still stop";
  // 0.15 rad left: K ≥ min(K_lim, 0.9 τ̄/|e|) with e = 0.85 rad pushing away from the limit.
  EXPECT_NEAR(floor(-2.85, -5, -2.0), 0.9 * 100 / 0.85, 1e-9);
  s.limit_stiffness(0) = 50;
  EXPECT_NEAR(floor(-2.85, -5, -2.0), 50, 1e-12) << "never stiffer than the stiff set";
  EXPECT_EQ(floor(-2.85, -5, -2.95), 0) << "K e would push it into the limit";
  EXPECT_EQ(floor(-2.85, 5, -2.0), 0) << "heading away from the lower limit";
  EXPECT_NEAR(floor(2.85, 5, 2.0), 50, 1e-12) << "the upper limit alike";
  // The floor is a bound the solvers keep; without limit_stiffness, none (the thesis's QP).
  const OneJointModel m(0.5, 0.0, -2.85, -5, 100);
  const Eigen::VectorXd q_ref = Eigen::VectorXd::Constant(1, -2.0);
  const AdaptiveProblem p = AdaptiveQp(s).Build(m, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1));
  for (const std::string& backend : qp::QpBackends()) {
    const qp::QpResult r = qp::MakeQpSolver(backend)->Solve(p.qp);
    ASSERT_TRUE(r.ok()) << backend << ": " << qp::ToString(r.status);
    EXPECT_GE(AdaptiveQp::Decode(m, p, r.x).K(0), 50 - 1e-6) << backend;
  }
  const AdaptiveProblem thesis =
      AdaptiveQp(AdaptiveQpSettings{}).Build(m, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1));
  EXPECT_EQ(thesis.qp.x_lower(thesis.stiffness_offset()), 0);
  s.limit_stiffness = Eigen::VectorXd::Constant(2, 1000);
  EXPECT_THROW(AdaptiveQp(s).Build(m, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1)),
               std::invalid_argument);
}

TEST(AdaptiveQpOneJoint, GainRateTermPullsTowardThePreviousGains) {
  // At e = ė = 0 the gains leave the dynamics: the objective in K is w_K K² + w_Δ(K − K_prev)²,
  // minimal at K = w_Δ K_prev / (w_K + w_Δ); the same for B.
  const OneJointModel m(0.5, 0.0, 0.1, 0.0, 100);
  const Eigen::VectorXd q_ref = Eigen::VectorXd::Constant(1, 0.1);
  AdaptiveQpSettings s;
  s.gain_rate_weight = 1e-3;
  PreviousGains previous{Eigen::VectorXd::Constant(1, 1000), Eigen::VectorXd::Constant(1, 20)};
  for (const std::string& backend : qp::QpBackends()) {
    const AdaptiveProblem p =
        AdaptiveQp(s).Build(m, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1), {}, previous);
    const qp::QpResult r = qp::MakeQpSolver(backend)->Solve(p.qp);
    ASSERT_TRUE(r.ok()) << backend;
    const AdaptiveGains g = AdaptiveQp::Decode(m, p, r.x);
    const double tol = backend == "goldfarb_idnani" ? 1e-9 : 1e-4;
    EXPECT_NEAR(g.K(0), 1e-3 * 1000 / (1e-5 + 1e-3), tol * 1000) << backend;
    EXPECT_NEAR(g.B(0), 1e-3 * 20 / (1e-5 + 1e-3), tol * 20) << backend;
  }
  // Without previous gains, or with w_Δ = 0, Eq. 3.25 alone: zero gains.
  const AdaptiveProblem none = AdaptiveQp(s).Build(m, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1));
  EXPECT_TRUE(none.qp.g.isZero());
  EXPECT_THROW(AdaptiveQp(s).Build(m, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1), {},
                                   {Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)}),
               std::invalid_argument);
}

TEST(AdaptiveQpOneJoint, MonotoneStiffnessKeepsThePreviousK) {
  // τ̄ = 100, e = 0.2 rad: K_prev = 300 is a floor (K_prev e = 60 ≤ 0.9 τ̄); K_prev = 1000 would
  // ask 200 N·m, so the floor is 0.9 τ̄ / |e| = 450.
  const OneJointModel m(0.5, 0.0, 0.1, 0.0, 100);
  const Eigen::VectorXd q_ref = Eigen::VectorXd::Constant(1, 0.3);
  AdaptiveQpSettings s;
  s.monotone_stiffness = true;
  const auto floor = [&](double k_prev) {
    const PreviousGains previous{Eigen::VectorXd::Constant(1, k_prev), Eigen::VectorXd::Zero(1)};
    return AdaptiveQp(s).Build(m, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1), {}, previous);
  };
  const AdaptiveProblem p = floor(300);
  EXPECT_EQ(p.qp.x_lower(p.stiffness_offset()), 300);
  const AdaptiveProblem capped = floor(1000);
  EXPECT_NEAR(capped.qp.x_lower(capped.stiffness_offset()), 0.9 * 100 / 0.2, 1e-9);
  for (const std::string& backend : qp::QpBackends()) {
    // No task: Eq. 3.25 alone would give K = 0; the floor keeps 300, the torque stays within τ̄.
    const qp::QpResult r = qp::MakeQpSolver(backend)->Solve(p.qp);
    ASSERT_TRUE(r.ok()) << backend << ": " << qp::ToString(r.status);
    const AdaptiveGains g = AdaptiveQp::Decode(m, p, r.x);
    EXPECT_NEAR(g.K(0), 300, 1e-4 * 300) << backend;
    const qp::QpResult rc = qp::MakeQpSolver(backend)->Solve(capped.qp);
    ASSERT_TRUE(rc.ok()) << backend << ": " << qp::ToString(rc.status);
    EXPECT_LE(std::abs(AdaptiveQp::Decode(m, capped, rc.x).tau(0)), 100 + 1e-6) << backend;
  }
  // Off, or without previous gains: Eq. 3.24's 0 ≤ K.
  const AdaptiveProblem first =
      AdaptiveQp(s).Build(m, {}, {}, {0}, q_ref, Eigen::VectorXd::Zero(1));
  EXPECT_EQ(first.qp.x_lower(first.stiffness_offset()), 0);
  s.monotone_stiffness = false;
  const AdaptiveProblem off = floor(300);
  EXPECT_EQ(off.qp.x_lower(off.stiffness_offset()), 0);
}

TEST(AdaptiveQpOneJoint, TorqueLimitsThatCannotHoldTheLoadAreInfeasible) {
  // q̈ ≥ −1 (Eq. 3.24) needs τ = I q̈ + c ≥ 1.5 N·m; the motor gives 1 N·m.
  const OneJointModel m(0.5, 2.0, 0.1, -2.0, 1.0);
  AdaptiveQpSettings s;
  s.max_joint_acceleration = 1;
  const AdaptiveProblem p = AdaptiveQp(s).Build(m, {}, {}, {0}, Eigen::VectorXd::Constant(1, 0.15),
                                                Eigen::VectorXd::Zero(1));
  for (const std::string& backend : qp::QpBackends()) {
    qp::QpResult r;
    EXPECT_NO_THROW(r = qp::MakeQpSolver(backend)->Solve(p.qp)) << backend;
    EXPECT_FALSE(r.ok()) << backend << ": " << qp::ToString(r.status);
    EXPECT_TRUE(r.x.allFinite()) << backend;
  }
}

TEST(AdaptiveQpOneJoint, RejectsBadArguments) {
  const OneJointModel m(0.5, 2.0, 0.1, -2.0, 1.0);
  const AdaptiveQp b(AdaptiveQpSettings{});
  const Eigen::VectorXd one = Eigen::VectorXd::Zero(1);
  EXPECT_THROW(b.Build(m, {}, {}, {1}, one, one), std::invalid_argument);
  EXPECT_THROW(b.Build(m, {}, {}, {0, 0}, one, one), std::invalid_argument);
  EXPECT_THROW(b.Build(m, {}, {}, {0}, Eigen::VectorXd::Zero(2), one), std::invalid_argument);
}

}  // namespace
}  // namespace ukemi::gains
