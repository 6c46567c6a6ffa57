// The post-impact adaptive-gain QP (thesis §3.3.2, Eq. 3.22–3.26):
//   - on hrp4like and JVRC-1 kneeling on knees and hands just after the impact (contact points at
//     rest, joints still moving): the solution satisfies Eq. 3.26 recomputed from the model (not
//     from the QP's rows), the bounds of Eq. 3.24, the torque limits and Eq. 3.22; both backends
//     and Ipopt agree;
//   - hrp4like with no task and no load: the gains are 0; with motors too weak to hold it: a
//     non-ok status, no throw, no NaN.
// The 1-dof closed forms are in adaptive_qp_one_joint_test.cc.
#include "controller/gains/adaptive_qp.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "controller/qp/qp.h"
#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/kneeling.h"
#include "tests/common/test_paths.h"
#include "tests/controller/qp/ipopt_reference.h"

namespace ukemi::gains {
namespace {

// ---------------------------------------------------------------------------------------------
// A robot kneeling forward on its knees and hands just after they hit the ground.

using RobotCase = test::KneelingCase;
RobotCase Hrp4like() { return test::Hrp4likeKneeling(test::Hrp4likeUrdf()); }
RobotCase Jvrc1() { return test::Jvrc1Kneeling(test::Jvrc1Urdf()); }
using test::KneelingWorld;
auto LandingPoints(const RobotCase& rc) { return test::KneelingPoints(rc); }

// Eq. 3.26 from the model: τ = H q̈ + c − Σ_points J_pᵀ f_p, f_p = Σ λ_k u_k, with q̈ and λ
// from the QP's solution x.
Eigen::VectorXd ImpliedTorques(const RobotModel& m, const AdaptiveProblem& p,
                               const Eigen::VectorXd& x) {
  const Eigen::VectorXd qdd = x.head(m.nv());
  const Eigen::VectorXd lambda = x.segment(p.lambda_offset(), p.num_lambda);
  Eigen::VectorXd tau = m.MassMatrix() * qdd + m.Bias();
  for (int k = 0; k < p.num_lambda; ++k) {
    const size_t ku = static_cast<size_t>(k);
    const std::string& f = p.generator_frames[ku];
    const Eigen::Vector3d p_F =
        m.FrameRotation(f).transpose() *
        (p.generator_points[ku] - m.PointPosition(f, Eigen::Vector3d::Zero()));
    tau -= m.PointJacobian(f, p_F).transpose() * (lambda(k) * p.generator_dirs[ku]);
  }
  return tau;
}

class KneelingAfterImpact : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    rc_ = GetParam() == "hrp4like" ? Hrp4like() : Jvrc1();
    robot_ = std::make_unique<RobotDescription>(LoadUrdf(rc_.urdf));
    // Post-impact: the landing points are at rest (inelastic impact), the rest still moves:
    // v in the null space of the points' Jacobians, joints up to 1.5 rad/s.
    const Eigen::VectorXd v = test::PostImpactVelocity(*robot_, rc_);
    v_ = v;
    world_ = KneelingWorld(*robot_, rc_, v);
  }

  const RobotModel& model() const { return world_->model(); }

  std::vector<wbc::SupportContact> Contacts() const {
    std::vector<wbc::SupportContact> out;
    for (const std::vector<std::string>* bodies : {&rc_.knees, &rc_.hands}) {
      for (const std::string& frame : *bodies) {
        wbc::SupportContact sc;
        sc.frame = frame;
        for (const auto& [f, p] : LandingPoints(rc_))
          if (f == frame) sc.points_W.push_back(model().PointPosition(f, p));
        out.push_back(sc);
      }
    }
    return out;
  }

  RobotCase rc_;
  std::unique_ptr<RobotDescription> robot_;
  std::unique_ptr<World> world_;
  Eigen::VectorXd v_;
};

TEST_P(KneelingAfterImpact, StateIsPostImpact) {
  // The world took the speeds as given, and the landing points are at rest.
  ASSERT_LE((model().generalized_velocity() - v_).cwiseAbs().maxCoeff(), 1e-9);
  for (const auto& [frame, p] : LandingPoints(rc_))
    EXPECT_LE((model().PointJacobian(frame, p) * v_).norm(), 1e-9) << frame;
  EXPECT_GE(model().joint_qd().cwiseAbs().maxCoeff(), 1.0);
}

TEST_P(KneelingAfterImpact, SelectionIsTheChainsToTheRoot) {
  const RobotModel& m = model();
  std::vector<std::string> frames = rc_.knees;
  frames.insert(frames.end(), rc_.hands.begin(), rc_.hands.end());
  std::set<std::string> got;
  for (int j : SelectImpactJoints(m, frames)) got.insert(m.joint_names()[static_cast<size_t>(j)]);
  // Legs down to the knees (not the ankles), the arms, the waist/chest; never neck nor ankles.
  for (const std::string& name : m.joint_names()) {
    const bool ankle = name.find("ANKLE") != std::string::npos;
    const bool neck = name.find("NECK") != std::string::npos;
    const bool finger = name.find("THUMB") != std::string::npos ||
                        name.find("INDEX") != std::string::npos ||
                        name.find("LITTLE") != std::string::npos;
    const bool expected = !ankle && !neck && !finger;
    EXPECT_EQ(got.count(name) == 1, expected) << name;
  }
  EXPECT_THROW(SelectImpactJoints(m, {"no_such_frame"}), std::invalid_argument);
}

TEST_P(KneelingAfterImpact, SatisfiesEq326AndAgreesAcrossBackendsAndIpopt) {
  const RobotModel& m = model();
  const int nv = m.nv(), nj = m.num_joints(), off = m.joint_velocity_offset();
  const std::vector<wbc::SupportContact> contacts = Contacts();
  std::vector<std::string> frames;
  for (const auto& c : contacts) frames.push_back(c.frame);
  const std::vector<int> selected = SelectImpactJoints(m, frames);
  // q_ref: the configuration at the impact, a few ticks ago along the motion; q̇_ref = 0 (§3.3).
  const Eigen::VectorXd q_ref = m.joint_q() - 0.02 * m.joint_qd();
  const Eigen::VectorXd qd_ref = Eigen::VectorXd::Zero(nj);
  // The joint limits as a high-weight posture task toward q_ref (§3.3.2), and the CoM held.
  tasks::PostureTask posture(m, q_ref);
  posture.weight = 100;
  posture.stiffness = 100;
  tasks::ComTask com(m.Com());
  com.weight = 10;
  AdaptiveQpSettings settings;
  const AdaptiveQp builder(settings);
  const AdaptiveProblem p = builder.Build(m, {&posture, &com}, contacts, selected, q_ref, qd_ref);
  const int ns = static_cast<int>(selected.size());
  ASSERT_EQ(p.num_selected, ns);
  ASSERT_EQ(p.qp.num_variables(), nv + p.num_lambda + 2 * ns);  // N_dof + N_c N_g + 2 N_m
  EXPECT_EQ(p.num_lambda, 6 * settings.generators);
  EXPECT_EQ(p.num_equalities, off + ns + 2 * static_cast<int>(contacts.size()));

  auto gi = qp::MakeQpSolver("goldfarb_idnani");
  const qp::QpResult r = gi->Solve(p.qp);
  ASSERT_TRUE(r.ok()) << qp::ToString(r.status);
  EXPECT_LE(qp::ConstraintViolation(p.qp, r.x), 1e-8);
  const AdaptiveGains a = AdaptiveQp::Decode(m, p, r.x);

  // Eq. 3.26 from the model.
  const Eigen::VectorXd qdd = r.x.head(nv);
  const Eigen::VectorXd tau = ImpliedTorques(m, p, r.x);
  const double scale = std::max(1.0, m.Bias().cwiseAbs().maxCoeff());
  EXPECT_LE(tau.head(off).cwiseAbs().maxCoeff(), 1e-8 * scale) << "floating base (Eq. 3.9)";
  const Eigen::VectorXd& effort = m.joint_effort();
  double selected_residual = 0;
  for (int i = 0; i < ns; ++i)
    selected_residual = std::max(selected_residual,
                                 std::abs(tau(off + selected[static_cast<size_t>(i)]) - a.tau(i)));
  for (int i = 0; i < ns; ++i) {
    const int j = selected[static_cast<size_t>(i)];
    const std::string& name = m.joint_names()[static_cast<size_t>(j)];
    EXPECT_NEAR(tau(off + j), a.tau(i), 1e-8 * scale) << name << " (Eq. 3.26)";
    EXPECT_NEAR(a.tau(i), a.K(i) * (q_ref(j) - m.joint_q()(j)) - a.B(i) * m.joint_qd()(j), 1e-9)
        << name;
    EXPECT_GE(a.K(i), -1e-9) << name;
    EXPECT_LE(a.K(i), settings.max_stiffness + 1e-9) << name;
    EXPECT_GE(a.B(i), -1e-9) << name;
    EXPECT_LE(a.B(i), settings.max_damping + 1e-9) << name;
  }
  for (int j = 0; j < nj; ++j)
    EXPECT_LE(std::abs(tau(off + j)), effort(j) * (1 + 1e-9) + 1e-8)
        << m.joint_names()[static_cast<size_t>(j)];
  EXPECT_GE(a.lambda.minCoeff(), -1e-9);
  // Eq. 3.22: tangential acceleration of each body's centroid cancels its velocity within ΔT
  // (≈ 0 here), each point's normal velocity after ΔT ≥ 0.
  const Eigen::VectorXd v = m.generalized_velocity();
  for (const wbc::SupportContact& sc : contacts) {
    const Eigen::Matrix3d R = m.FrameRotation(sc.frame);
    const Eigen::Vector3d o = m.PointPosition(sc.frame, Eigen::Vector3d::Zero());
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& pw : sc.points_W) centroid += pw / static_cast<double>(sc.points_W.size());
    const Eigen::Vector3d c_F = R.transpose() * (centroid - o);
    const Eigen::Vector3d vel = m.PointJacobian(sc.frame, c_F) * v;
    const Eigen::Vector3d acc = m.PointJacobian(sc.frame, c_F) * qdd + m.PointJdotV(sc.frame, c_F);
    const Eigen::Vector3d next = vel + settings.dt * acc;
    EXPECT_LE((next - next.dot(sc.normal_W) * sc.normal_W).norm(), 1e-8) << sc.frame;
    for (const auto& pw : sc.points_W) {
      const Eigen::Vector3d p_F = R.transpose() * (pw - o);
      const double vn = sc.normal_W.dot(
          m.PointJacobian(sc.frame, p_F) * v +
          settings.dt * (m.PointJacobian(sc.frame, p_F) * qdd + m.PointJdotV(sc.frame, p_F)));
      EXPECT_GE(vn, -1e-8) << sc.frame;
    }
  }
  // Not a trivial solution: the contacts carry the robot, the joints damp their motion.
  EXPECT_GT(a.lambda.sum(), 0.3 * m.total_mass() * 9.81);
  EXPECT_GT(a.B.maxCoeff(), 1.0);
  EXPECT_GT(a.tau.cwiseAbs().maxCoeff(), 1.0);

  // The same problem by the interior-point backend and by Ipopt.
  auto alglib = qp::MakeQpSolver("alglib");
  const qp::QpResult ra = alglib->Solve(p.qp);
  ASSERT_TRUE(ra.ok()) << qp::ToString(ra.status);
  const double obj_tol = 1e-6 * std::max(1.0, std::abs(r.objective));
  EXPECT_NEAR(ra.objective, r.objective, obj_tol);
  EXPECT_LE(qp::ConstraintViolation(p.qp, ra.x), 1e-6);
  const double x_scale = std::max(1.0, r.x.cwiseAbs().maxCoeff());
  EXPECT_LE((ra.x - r.x).cwiseAbs().maxCoeff(), 1e-3 * x_scale);
  const qp::testing::IpoptReference ref = qp::testing::SolveWithIpopt(p.qp);
  ASSERT_TRUE(ref.solved) << "Ipopt status " << ref.status;
  EXPECT_NEAR(ref.objective, r.objective, obj_tol);
  EXPECT_LE((ref.x - r.x).cwiseAbs().maxCoeff(), 1e-3 * x_scale);
  // Solution agreement on the gains themselves, in their units.
  EXPECT_LE((ref.x - r.x).tail(2 * ns).cwiseAbs().maxCoeff(), 1e-2 * std::max(1.0, a.B.maxCoeff()));
  std::printf(
      "[ %s ] n = %d, m_eq = %d, m_in = %d; goldfarb_idnani %.3f ms (%d it), alglib %.3f ms"
      " (%d it); max |K| %.1f, max |B| %.1f, max |τ_S| %.1f; Eq. 3.26 residuals: base %.1e,"
      " selected %.1e; |Δobjective| alglib %.1e, Ipopt %.1e (objective %.6g)\n",
      GetParam().c_str(), p.qp.num_variables(), p.num_equalities, p.num_inequalities,
      r.solve_time_ms, r.iterations, ra.solve_time_ms, ra.iterations, a.K.maxCoeff(),
      a.B.maxCoeff(), a.tau.cwiseAbs().maxCoeff(), tau.head(off).cwiseAbs().maxCoeff(),
      selected_residual, std::abs(ra.objective - r.objective),
      std::abs(ref.objective - r.objective), r.objective);
}

TEST_P(KneelingAfterImpact, NonSelectedServoLawFixesTheirTorques) {
  const RobotModel& m = model();
  const int nj = m.num_joints(), off = m.joint_velocity_offset();
  const std::vector<wbc::SupportContact> contacts = Contacts();
  std::vector<std::string> frames;
  for (const auto& c : contacts) frames.push_back(c.frame);
  const std::vector<int> selected = SelectImpactJoints(m, frames);
  const Eigen::VectorXd q_ref = m.joint_q() - 0.02 * m.joint_qd();
  tasks::PostureTask posture(m, q_ref);
  posture.weight = 100;
  NonSelectedServos servos;
  servos.K = Eigen::VectorXd::Constant(nj, 50);
  servos.B = Eigen::VectorXd::Constant(nj, 2);
  const AdaptiveQp builder(AdaptiveQpSettings{});
  const AdaptiveProblem p =
      builder.Build(m, {&posture}, contacts, selected, q_ref, Eigen::VectorXd::Zero(nj), servos);
  auto gi = qp::MakeQpSolver("goldfarb_idnani");
  const qp::QpResult r = gi->Solve(p.qp);
  ASSERT_TRUE(r.ok()) << qp::ToString(r.status);
  const Eigen::VectorXd tau = ImpliedTorques(m, p, r.x);
  std::set<int> sel(selected.begin(), selected.end());
  int checked = 0;
  for (int j = 0; j < nj; ++j) {
    if (sel.count(j)) continue;
    const double law = std::clamp(50 * (q_ref(j) - m.joint_q()(j)) - 2 * m.joint_qd()(j),
                                  -m.joint_effort()(j), m.joint_effort()(j));
    EXPECT_NEAR(tau(off + j), law, 1e-8 * std::max(1.0, m.Bias().cwiseAbs().maxCoeff()))
        << m.joint_names()[static_cast<size_t>(j)];
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, KneelingAfterImpact, ::testing::Values("hrp4like", "jvrc1"),
                         [](const auto& info) { return info.param; });

// hrp4like without gravity, at rest, no contacts, no task: nothing asks for torque, K = B = 0.
TEST(AdaptiveQpHrp4like, NoTaskNoGravityGivesZeroGains) {
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  WorldSpec spec;
  spec.sim.gravity = 0;
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0, 0, 1);
  World world(robot, spec);
  const RobotModel& m = world.model();
  std::vector<int> all(static_cast<size_t>(m.num_joints()));
  for (int j = 0; j < m.num_joints(); ++j) all[static_cast<size_t>(j)] = j;
  const Eigen::VectorXd q_ref = m.joint_q() + Eigen::VectorXd::Constant(m.num_joints(), 0.05);
  const AdaptiveProblem p =
      AdaptiveQp(AdaptiveQpSettings{})
          .Build(m, {}, {}, all, q_ref, Eigen::VectorXd::Zero(m.num_joints()));
  for (const std::string& backend : qp::QpBackends()) {
    const qp::QpResult r = qp::MakeQpSolver(backend)->Solve(p.qp);
    ASSERT_TRUE(r.ok()) << backend;
    const AdaptiveGains a = AdaptiveQp::Decode(m, p, r.x);
    const double tol = backend == "goldfarb_idnani" ? 1e-9 : 1e-4;  // IPM: inside K, B ≥ 0.
    EXPECT_LE(a.K.cwiseAbs().maxCoeff(), tol) << backend;
    EXPECT_LE(a.B.cwiseAbs().maxCoeff(), tol) << backend;
    EXPECT_LE(r.x.head(m.nv()).cwiseAbs().maxCoeff(), tol) << backend;
  }
}

// hrp4like kneeling with motors 1000 times too weak and q̈ bounded: cannot hold itself up.
TEST(AdaptiveQpHrp4like, WeakMotorsAreInfeasibleWithoutThrowOrNaN) {
  const RobotCase rc = Hrp4like();
  const RobotDescription robot = LoadUrdf(rc.urdf);
  auto world = KneelingWorld(robot, rc, {}, 1e-3);
  const RobotModel& m = world->model();
  std::vector<wbc::SupportContact> contacts;
  for (const std::string& frame : rc.knees) {
    wbc::SupportContact sc;
    sc.frame = frame;
    sc.points_W.push_back(m.PointPosition(frame, Eigen::Vector3d(0.06, 0, -0.05)));
    contacts.push_back(sc);
  }
  AdaptiveQpSettings s;
  s.max_joint_acceleration = 0.5;
  const AdaptiveProblem p = AdaptiveQp(s).Build(m, {}, contacts, SelectImpactJoints(m, rc.knees),
                                                m.joint_q(), Eigen::VectorXd::Zero(m.num_joints()));
  for (const std::string& backend : qp::QpBackends()) {
    qp::QpResult r;
    EXPECT_NO_THROW(r = qp::MakeQpSolver(backend)->Solve(p.qp)) << backend;
    EXPECT_FALSE(r.ok()) << backend << ": " << qp::ToString(r.status);
    EXPECT_TRUE(r.x.allFinite()) << backend;
  }
  EXPECT_FALSE(qp::testing::SolveWithIpopt(p.qp).solved);
}

}  // namespace
}  // namespace ukemi::gains
