// The limb's force map and polytopes (thesis §4.1.1, Eq. 4.4–4.8):
//   - a planar 2-link arm (a RobotModel in closed form, no World): C = −J⁻ᵀ in the arm's plane,
//     d = J⁻ᵀ c − Λ J̇q̇, the polytope is the flat parallelogram; stretched (singular), a segment;
//   - hrp4like and JVRC-1 standing and kneeling just after landing (joints moving): for both
//     hands and feet, Eq. 4.6 against a direct KKT solve of Eq. 4.4–4.5 at random torques in the
//     box, and the polytopes finite, non-empty, inside the friction cone; the closed-form box
//     image equal to the CGAL hull of all the corners (hrp4like's arms have parallel
//     generators), the cone intersection to a brute-force vertex enumeration, every call the
//     same bit for bit.
#include "controller/polytopes/limb_polytope.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/kneeling.h"
#include "tests/common/test_paths.h"
#include "tests/controller/polytopes/brute_force.h"

namespace ukemi::polytopes {
namespace {

// A fixed-base planar 2-link arm in the x-y plane of the world, gravity along −y; frame "tip"
// at the end of link 2. H, c, J, J̇v in closed form.
class TwoLinkArm : public RobotModel {
 public:
  TwoLinkArm(double q1, double q2, double qd1, double qd2)
      : q_(Eigen::Vector2d(q1, q2)), qd_(Eigen::Vector2d(qd1, qd2)) {
    names_ = {"shoulder", "elbow"};
    lower_ = Eigen::Vector2d::Constant(-3.0);
    upper_ = Eigen::Vector2d::Constant(3.0);
    effort_ = Eigen::Vector2d(40.0, 25.0);
    vlim_ = Eigen::Vector2d::Constant(10.0);
  }
  static constexpr double l1 = 0.3, l2 = 0.25, m1 = 2.0, m2 = 1.5, lc1 = 0.15, lc2 = 0.12,
                          I1 = 0.02, I2 = 0.01, g = 9.81;

  int nv() const override { return 2; }
  int num_joints() const override { return 2; }
  int joint_velocity_offset() const override { return 0; }
  const std::vector<std::string>& joint_names() const override { return names_; }
  const Eigen::VectorXd& joint_lower() const override { return lower_; }
  const Eigen::VectorXd& joint_upper() const override { return upper_; }
  const Eigen::VectorXd& joint_effort() const override { return effort_; }
  const Eigen::VectorXd& joint_velocity_limit() const override { return vlim_; }
  double total_mass() const override { return m1 + m2; }
  const Eigen::VectorXd& generalized_velocity() const override { return qd_; }
  const Eigen::VectorXd& joint_q() const override { return q_; }
  const Eigen::VectorXd& joint_qd() const override { return qd_; }
  void CalcMassMatrix(Eigen::MatrixXd& H) const override {
    const double c2 = std::cos(q_(1));
    H.resize(2, 2);
    H(0, 0) = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    H(0, 1) = H(1, 0) = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    H(1, 1) = I2 + m2 * lc2 * lc2;
  }
  void CalcBias(Eigen::VectorXd& c) const override {
    const double h = m2 * l1 * lc2 * std::sin(q_(1));
    const double c1 = std::cos(q_(0)), c12 = std::cos(q_(0) + q_(1));
    c = Eigen::Vector2d(-h * qd_(1) * qd_(1) - 2 * h * qd_(0) * qd_(1) +
                            (m1 * lc1 + m2 * l1) * g * c1 + m2 * lc2 * g * c12,
                        h * qd_(0) * qd_(0) + m2 * lc2 * g * c12);
  }
  FrameId FindFrame(const std::string& frame) const override {
    return frame == "tip" ? FrameId{0} : FrameId{};
  }
  Eigen::Vector3d CalcPointPosition(FrameId, const Eigen::Vector3d&) const override {
    const double a = q_(0), b = q_(0) + q_(1);
    return {l1 * std::cos(a) + l2 * std::cos(b), l1 * std::sin(a) + l2 * std::sin(b), 0.0};
  }
  void CalcPointJacobian(FrameId, const Eigen::Vector3d&,
                         Eigen::Ref<Eigen::MatrixXd> J) const override {
    J = J3();
  }
  Eigen::Vector3d CalcPointJdotV(FrameId, const Eigen::Vector3d&) const override {
    const double a = q_(0), b = q_(0) + q_(1), w1 = qd_(0), w12 = qd_(0) + qd_(1);
    return {-l1 * w1 * w1 * std::cos(a) - l2 * w12 * w12 * std::cos(b),
            -l1 * w1 * w1 * std::sin(a) - l2 * w12 * w12 * std::sin(b), 0.0};
  }
  Eigen::Matrix3d CalcFrameRotation(FrameId) const override { return Eigen::Matrix3d::Identity(); }
  Eigen::Vector3d Com() const override { return Eigen::Vector3d::Zero(); }
  void CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const override { J.setZero(); }
  Eigen::Vector3d ComJdotV() const override { return Eigen::Vector3d::Zero(); }
  Eigen::Vector3d RelativePointPositionAt(const Eigen::VectorXd&, const std::string&,
                                          const Eigen::Vector3d&,
                                          const std::string&) const override {
    return Eigen::Vector3d::Zero();
  }

  Eigen::Matrix<double, 3, 2> J3() const {
    const double a = q_(0), b = q_(0) + q_(1);
    Eigen::Matrix<double, 3, 2> J = Eigen::Matrix<double, 3, 2>::Zero();
    J << -l1 * std::sin(a) - l2 * std::sin(b), -l2 * std::sin(b),
        l1 * std::cos(a) + l2 * std::cos(b), l2 * std::cos(b), 0.0, 0.0;
    return J;
  }

 private:
  Eigen::VectorXd q_, qd_;
  std::vector<std::string> names_;
  Eigen::VectorXd lower_, upper_, effort_, vlim_;
};

// F of Eq. 4.4–4.5 solved directly: [H_c −J_cᵀ; J_c 0] [q̈; F] = [τ − c_c; −J̇_c q̇]. For a
// rank-deficient J_c, F along the left null space of J_c is arbitrary.
Eigen::Vector3d KktForce(const LimbDynamics& limb, const Eigen::VectorXd& tau) {
  const int n = static_cast<int>(limb.joints.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 3, n + 3);
  K.topLeftCorner(n, n) = limb.H;
  K.topRightCorner(n, 3) = -limb.J.transpose();
  K.bottomLeftCorner(3, n) = limb.J;
  Eigen::VectorXd rhs(n + 3);
  rhs << tau - limb.c, -limb.Jdot_qdot;
  return Eigen::FullPivLU<Eigen::MatrixXd>(K).solve(rhs).tail<3>();
}

TEST(TwoLinkArm, ForceMapIsTheStaticsInThePlane) {
  const TwoLinkArm arm(0.4, 1.1, 0.8, -1.3);
  const LimbDynamics limb = ComputeLimbDynamics(arm, "tip", Eigen::Vector3d::Zero(), {0, 1});
  EXPECT_EQ(limb.rank, 2);  // No force along z can be produced or resisted by the torques.
  const Eigen::Matrix2d J2 = arm.J3().topRows<2>();
  const Eigen::Matrix2d JinvT = J2.transpose().inverse();
  const Eigen::Matrix2d H = arm.MassMatrix();
  const Eigen::Matrix2d Lambda2 = (J2 * H.inverse() * J2.transpose()).inverse();
  // C = −Λ J H⁻¹ = −J⁻ᵀ for a square J; d = Λ (J H⁻¹ c − J̇q̇) = J⁻ᵀ c − Λ J̇q̇ (Eq. 4.6).
  EXPECT_LT((limb.C.topRows<2>() - (-JinvT)).norm(), 1e-10 * JinvT.norm());
  EXPECT_LT(limb.C.row(2).norm(), 1e-12);
  const Eigen::Vector2d d2 =
      JinvT * arm.Bias() - Lambda2 * arm.PointJdotV("tip", Eigen::Vector3d::Zero()).head<2>();
  EXPECT_LT((limb.d.head<2>() - d2).norm(), 1e-10 * d2.norm());
  EXPECT_NEAR(limb.d(2), 0.0, 1e-12);
  for (const Eigen::Vector2d& tau : {Eigen::Vector2d(10.0, -3.0), Eigen::Vector2d(-40.0, 25.0)}) {
    const Eigen::Vector3d F = limb.C * tau + limb.d;
    EXPECT_LT((F - KktForce(limb, tau)).norm(), 1e-9 * F.norm());
    // Statics: the torques balance the force and the bias along the motion J q̈ = −J̇q̇.
    const Eigen::Vector2d qdd = H.inverse() * (J2.transpose() * F.head<2>() + tau - arm.Bias());
    EXPECT_LT((J2 * qdd + arm.PointJdotV("tip", Eigen::Vector3d::Zero()).head<2>()).norm(), 1e-9);
  }

  // The polytope: a flat parallelogram with the images of (±τ̄₁, ±τ̄₂) as vertices; the cone of
  // a wall of normal +x cuts it.
  const ContactPolytope cp = ComputeContactPolytope(arm, "tip", Eigen::Vector3d::Zero(), {0, 1},
                                                    Eigen::Vector3d::UnitX(), 0.5, 4);
  ASSERT_TRUE(cp.actuation.ok());
  EXPECT_EQ(cp.actuation.dimension, 2);
  EXPECT_EQ(cp.actuation.num_vertices(), 4);
  for (double s1 : {-1.0, 1.0})
    for (double s2 : {-1.0, 1.0}) {
      const Eigen::Vector3d v = limb.C * Eigen::Vector2d(40.0 * s1, 25.0 * s2) + limb.d;
      double best = 1e300;
      for (Eigen::Index i = 0; i < 4; ++i)
        best = std::min(best, (cp.actuation.vertices.col(i) - v).norm());
      EXPECT_LT(best, 1e-9 * v.norm());
    }
  ASSERT_TRUE(cp.ok()) << ToString(cp.feasible.status);
  EXPECT_EQ(cp.feasible.dimension, 2);
  const double tol = 1e-9 * cp.actuation.vertices.colwise().norm().maxCoeff();
  for (Eigen::Index i = 0; i < cp.feasible.vertices.cols(); ++i) {
    const Eigen::Vector3d v = cp.feasible.vertices.col(i);
    EXPECT_LE(cp.cone.MaxViolation(v), tol);
    EXPECT_LE(cp.actuation.H.MaxViolation(v), tol);
  }
}

TEST(TwoLinkArm, StretchedArmGivesASegment) {
  const TwoLinkArm arm(0.4, 0.0, 0.0, 0.0);
  const LimbDynamics limb = ComputeLimbDynamics(arm, "tip", Eigen::Vector3d::Zero(), {0, 1});
  EXPECT_EQ(limb.rank, 1);
  EXPECT_TRUE(limb.C.allFinite());
  EXPECT_TRUE(limb.d.allFinite());
  const ContactPolytope cp = ComputeContactPolytope(arm, "tip", Eigen::Vector3d::Zero(), {0, 1},
                                                    Eigen::Vector3d::UnitY(), 0.5, 4);
  ASSERT_TRUE(cp.actuation.ok());
  EXPECT_EQ(cp.actuation.dimension, 1);
  // Only forces across the arm (along −sin, cos of q1) are produced by the torques.
  const Eigen::Vector3d across(-std::sin(0.4), std::cos(0.4), 0.0);
  const Eigen::Vector3d e = cp.actuation.vertices.col(1) - cp.actuation.vertices.col(0);
  EXPECT_NEAR(std::abs(e.normalized().dot(across)), 1.0, 1e-9);
}

TEST(TwoLinkArm, BadArgumentsThrow) {
  const TwoLinkArm arm(0.4, 1.1, 0.0, 0.0);
  EXPECT_THROW(ComputeLimbDynamics(arm, "nope", Eigen::Vector3d::Zero(), {0, 1}),
               std::invalid_argument);
  EXPECT_THROW(ComputeLimbDynamics(arm, "tip", Eigen::Vector3d::Zero(), {}), std::invalid_argument);
  EXPECT_THROW(ComputeLimbDynamics(arm, "tip", Eigen::Vector3d::Zero(), {0, 2}),
               std::invalid_argument);
  EXPECT_THROW(JointIndices(arm, {"shoulder", "wrist"}), std::invalid_argument);
  EXPECT_EQ(JointIndices(arm, {"elbow", "shoulder"}), (std::vector<int>{1, 0}));
}

// ---------------------------------------------------------------------------------------------
// hrp4like and JVRC-1.

struct Limb {
  std::string frame;
  Eigen::Vector3d p_F;
  std::vector<std::string> joints;
};

struct RobotLimbs {
  test::KneelingCase kneeling;
  std::vector<Limb> limbs;  // Right hand, left hand, right foot, left foot.
  std::map<std::string, double> standing;
};

RobotLimbs Hrp4like() {
  RobotLimbs r{test::Hrp4likeKneeling(test::Hrp4likeUrdf()), {}, {}};
  for (const std::string s : {"R", "L"}) {
    r.limbs.push_back({s + "_wrist",
                       Eigen::Vector3d::Zero(),
                       {s + "_SHOULDER_P", s + "_SHOULDER_R", s + "_SHOULDER_Y", s + "_ELBOW_P",
                        s + "_WRIST_Y", s + "_WRIST_P", s + "_WRIST_R"}});
  }
  for (const std::string s : {"R", "L"}) {
    r.limbs.push_back({s + "_sole",
                       Eigen::Vector3d::Zero(),
                       {s + "_HIP_Y", s + "_HIP_R", s + "_HIP_P", s + "_KNEE_P", s + "_ANKLE_P",
                        s + "_ANKLE_R"}});
    r.standing[s + "_HIP_P"] = -0.4;
    r.standing[s + "_KNEE_P"] = 0.8;
    r.standing[s + "_ANKLE_P"] = -0.4;
    r.standing[s + "_ELBOW_P"] = -0.5;  // Straight arms are singular (StraightArmsAreFlat).
  }
  return r;
}

RobotLimbs Jvrc1() {
  RobotLimbs r{test::Jvrc1Kneeling(test::Jvrc1Urdf()), {}, {}};
  for (const std::string s : {"r", "l"}) {
    const std::string S = s == "r" ? "R" : "L";
    r.limbs.push_back({s + "_wrist",
                       Eigen::Vector3d::Zero(),
                       {S + "_SHOULDER_P", S + "_SHOULDER_R", S + "_SHOULDER_Y", S + "_ELBOW_P",
                        S + "_ELBOW_Y", S + "_WRIST_R", S + "_WRIST_Y"}});
  }
  for (const std::string s : {"r", "l"}) {
    const std::string S = s == "r" ? "R" : "L";
    r.limbs.push_back(
        {s + "_ankle",
         Eigen::Vector3d::Zero(),
         {S + "_HIP_P", S + "_HIP_R", S + "_HIP_Y", S + "_KNEE", S + "_ANKLE_R", S + "_ANKLE_P"}});
    r.standing[S + "_HIP_P"] = -0.4;
    r.standing[S + "_KNEE"] = 0.8;
    r.standing[S + "_ANKLE_P"] = -0.4;
    r.standing[S + "_ELBOW_P"] = -0.5;
  }
  return r;
}

class RobotPolytopes : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {
 protected:
  void SetUp() override {
    const auto& [name, pose] = GetParam();
    limbs_ = name == "hrp4like" ? Hrp4like() : Jvrc1();
    robot_ = std::make_unique<RobotDescription>(LoadUrdf(limbs_.kneeling.urdf));
    if (pose == "kneeling") {
      world_ = test::KneelingWorld(*robot_, limbs_.kneeling,
                                   test::PostImpactVelocity(*robot_, limbs_.kneeling));
    } else {
      WorldSpec spec;
      spec.sim.gravity = 9.81;
      spec.robot.posture = limbs_.standing;
      world_ = std::make_unique<World>(*robot_, spec);
    }
  }
  const RobotModel& model() const { return world_->model(); }

  RobotLimbs limbs_;
  std::unique_ptr<RobotDescription> robot_;
  std::unique_ptr<World> world_;
};

TEST_P(RobotPolytopes, ForceMapSolvesTheLimbDynamics) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Limb& l : limbs_.limbs) {
    SCOPED_TRACE(l.frame);
    const std::vector<int> joints = JointIndices(model(), l.joints);
    const LimbDynamics limb = ComputeLimbDynamics(model(), l.frame, l.p_F, joints);
    EXPECT_EQ(limb.rank, 3);
    ASSERT_TRUE(limb.C.allFinite() && limb.d.allFinite());
    EXPECT_LT((limb.Lambda - limb.Lambda.transpose()).norm(), 1e-9 * limb.Lambda.norm());
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd tau(static_cast<Eigen::Index>(joints.size()));
      for (std::size_t a = 0; a < joints.size(); ++a)
        tau(static_cast<Eigen::Index>(a)) = u(rng) * model().joint_effort()(joints[a]);
      const Eigen::Vector3d F = limb.C * tau + limb.d;  // Eq. 4.6
      const Eigen::Vector3d F_kkt = KktForce(limb, tau);
      EXPECT_LT((F - F_kkt).norm(), 1e-8 * std::max(1.0, F_kkt.norm()))
          << F.transpose() << " vs " << F_kkt.transpose();
    }
  }
}

TEST_P(RobotPolytopes, HandsAndFeetPolytopesAreFiniteNonEmptyInTheCone) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (const Limb& l : limbs_.limbs) {
    SCOPED_TRACE(l.frame);
    const std::vector<int> joints = JointIndices(model(), l.joints);
    const ContactPolytope cp = ComputeContactPolytope(model(), l.frame, l.p_F, joints, up, 0.7, 8);
    ASSERT_TRUE(cp.actuation.ok()) << ToString(cp.actuation.status);
    EXPECT_EQ(cp.actuation.dimension, 3);
    ASSERT_TRUE(cp.ok()) << ToString(cp.feasible.status);
    EXPECT_EQ(cp.feasible.dimension, 3);
    EXPECT_TRUE(cp.feasible.vertices.allFinite());
    EXPECT_TRUE(cp.feasible.H.G.allFinite() && cp.feasible.H.h.allFinite());
    const double tol = 1e-9 * std::max(1.0, cp.actuation.vertices.colwise().norm().maxCoeff());
    for (Eigen::Index i = 0; i < cp.feasible.vertices.cols(); ++i) {
      const Eigen::Vector3d v = cp.feasible.vertices.col(i);
      EXPECT_LE(cp.cone.MaxViolation(v), tol);
      EXPECT_LE(cp.actuation.H.MaxViolation(v), tol);
      EXPECT_LE(cp.feasible.H.MaxViolation(v), tol);
    }
    // The box corners' images are inside the actuation polytope.
    const Eigen::Matrix3Xd corners = BoxImageCorners(cp.limb.C, cp.limb.d, cp.tau_lo, cp.tau_hi);
    for (Eigen::Index i = 0; i < corners.cols(); ++i)
      EXPECT_LE(cp.actuation.H.MaxViolation(corners.col(i)), tol);
  }
}

using testing::BruteForceVertices;

// Each column of `a` within tol of a column of `b`.
void ExpectColumnsIn(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b, double tol) {
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    double best = 1e300;
    for (Eigen::Index k = 0; k < b.cols(); ++k) best = std::min(best, (a.col(i) - b.col(k)).norm());
    EXPECT_LT(best, tol) << a.col(i).transpose();
  }
}

TEST_P(RobotPolytopes, PolytopesAreTheHullOfTheCornersAndTheBruteForceVertices) {
  // The closed-form box image (the arms of hrp4like have parallel generators) against the CGAL
  // hull of all 2ⁿ corners; the cone intersection against a brute-force enumeration; every call
  // the same bit for bit.
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (const Limb& l : limbs_.limbs) {
    SCOPED_TRACE(l.frame);
    const std::vector<int> joints = JointIndices(model(), l.joints);
    const ContactPolytope cp = ComputeContactPolytope(model(), l.frame, l.p_F, joints, up, 0.7, 8);
    ASSERT_TRUE(cp.ok());
    const Polytope all = ConvexHull(BoxImageCorners(cp.limb.C, cp.limb.d, cp.tau_lo, cp.tau_hi));
    ASSERT_TRUE(all.ok());
    const double scale = std::max(1.0, all.vertices.colwise().norm().maxCoeff());
    const double tol = 1e-9 * scale;
    EXPECT_EQ(cp.actuation.num_vertices(), all.num_vertices());
    EXPECT_EQ(cp.actuation.H.rows(), all.H.rows());
    ExpectColumnsIn(cp.actuation.vertices, all.vertices, tol);
    ExpectColumnsIn(all.vertices, cp.actuation.vertices, tol);
    const std::vector<Eigen::Vector3d> brute =
        BruteForceVertices(HRep::Stack(cp.actuation.H, cp.cone), tol);
    Eigen::Matrix3Xd bm(3, static_cast<Eigen::Index>(brute.size()));
    for (std::size_t i = 0; i < brute.size(); ++i) bm.col(static_cast<Eigen::Index>(i)) = brute[i];
    EXPECT_EQ(cp.feasible.num_vertices(), bm.cols());
    ExpectColumnsIn(cp.feasible.vertices, bm, 1e-7 * scale);
    ExpectColumnsIn(bm, cp.feasible.vertices, 1e-7 * scale);
    for (int call = 0; call < 3; ++call) {
      const ContactPolytope again =
          ComputeContactPolytope(cp.limb, cp.tau_lo, cp.tau_hi, up, 0.7, 8);
      EXPECT_EQ(again.actuation.vertices, cp.actuation.vertices);
      EXPECT_EQ(again.actuation.H.G, cp.actuation.H.G);
      EXPECT_EQ(again.actuation.H.h, cp.actuation.H.h);
      EXPECT_EQ(again.actuation.faces, cp.actuation.faces);
      EXPECT_EQ(again.feasible.vertices, cp.feasible.vertices);
      EXPECT_EQ(again.feasible.H.G, cp.feasible.H.G);
      EXPECT_EQ(again.feasible.H.h, cp.feasible.H.h);
      EXPECT_EQ(again.feasible.faces, cp.feasible.faces);
    }
  }
}

TEST(Hrp4like, StraightArmsAreFlat) {
  // All joints at 0: the arms hang straight, the hands' limbs are singular (rank 2): Λ_c is the
  // pseudo-inverse, the force map still solves the dynamics and the polytope is a polygon.
  const RobotLimbs limbs = Hrp4like();
  const RobotDescription robot = LoadUrdf(limbs.kneeling.urdf);
  WorldSpec spec;
  spec.sim.gravity = 9.81;
  const World world(robot, spec);
  for (const Limb& l : {limbs.limbs[0], limbs.limbs[1]}) {
    SCOPED_TRACE(l.frame);
    const std::vector<int> joints = JointIndices(world.model(), l.joints);
    const ContactPolytope cp = ComputeContactPolytope(world.model(), l.frame, l.p_F, joints,
                                                      Eigen::Vector3d::UnitX(), 0.7, 8);
    EXPECT_EQ(cp.limb.rank, 2);
    ASSERT_TRUE(cp.actuation.ok());
    EXPECT_EQ(cp.actuation.dimension, 2);
    EXPECT_TRUE(cp.actuation.vertices.allFinite());
    EXPECT_NE(cp.feasible.status, PolytopeStatus::kNonFinite);
    const Eigen::VectorXd tau = 0.3 * cp.tau_hi;
    const Eigen::Vector3d F = cp.limb.C * tau + cp.limb.d, F_kkt = KktForce(cp.limb, tau);
    // Along the arm F is not determined by Eq. 4.4–4.5: compare across it only.
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(cp.limb.J, Eigen::ComputeFullU);
    const Eigen::Vector3d along = svd.matrixU().col(2);
    const Eigen::Vector3d dF = F - F_kkt;
    EXPECT_LT((dF - dF.dot(along) * along).norm(), 1e-8 * std::max(1.0, F_kkt.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, RobotPolytopes,
                         ::testing::Combine(::testing::Values("hrp4like", "jvrc1"),
                                            ::testing::Values("standing", "kneeling")),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });

}  // namespace
}  // namespace ukemi::polytopes
