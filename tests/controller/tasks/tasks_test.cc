// Every task's error, Jacobian and J̇q̇ against central finite differences along the motion,
// on hrp4like and JVRC-1 at random states (Eq. 3.1–3.8): with ϑ = target − current,
//   dϑ/dt = −J q̇   and   d(J q̇)/dt at fixed q̇ = J̇ q̇.
#include "controller/tasks/tasks.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <random>

#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/test_paths.h"

namespace ukemi {
namespace {

struct State {
  Eigen::Vector3d p, rpy, w, v;
  std::map<std::string, double> q, qd;
};

Eigen::Vector3d RpyOf(const Eigen::Matrix3d& R) {
  // Inverse of RotationFromRpy (R = Rz(yaw) Ry(pitch) Rx(roll)), away from pitch = ±90°.
  return {std::atan2(R(2, 1), R(2, 2)), -std::asin(R(2, 0)), std::atan2(R(1, 0), R(0, 0))};
}

class TaskFiniteDifferences : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const std::string urdf = GetParam() == "hrp4like" ? test::Hrp4likeUrdf() : test::Jvrc1Urdf();
    robot_ = std::make_unique<RobotDescription>(LoadUrdf(urdf));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    s_.p = Eigen::Vector3d(0.1, -0.2, 0.9);
    s_.rpy = Eigen::Vector3d(0.2 * u(rng), 0.3 * u(rng), u(rng));
    s_.w = Eigen::Vector3d(u(rng), u(rng), u(rng));
    s_.v = Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (const auto& b : robot_->bodies) {
      const auto& j = b.joint;
      if (j.type != JointType::kRevolute) continue;
      const double lo = j.has_limits ? j.lower : -1, hi = j.has_limits ? j.upper : 1;
      s_.q[j.name] = 0.5 * (lo + hi) + 0.3 * (hi - lo) * u(rng);
      s_.qd[j.name] = 1.5 * u(rng);
    }
  }

  /// A world at the state advanced by `h` along the velocity (first order in h; the finite
  /// differences below are central so the error is O(h²)).
  std::unique_ptr<World> At(double h) const {
    WorldSpec spec;
    spec.sim.gravity = 9.81;
    spec.robot.ground_clearance.reset();
    const Eigen::Matrix3d R0 = RotationFromRpy(s_.rpy.x(), s_.rpy.y(), s_.rpy.z());
    const double angle = s_.w.norm() * h;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, s_.w.normalized()).toRotationMatrix() * R0;
    spec.robot.base_rpy = RpyOf(R);
    spec.robot.base_position = s_.p + h * s_.v;
    spec.robot.base_angular_velocity = s_.w;
    spec.robot.base_linear_velocity = s_.v;
    for (const auto& [name, q] : s_.q) spec.robot.posture[name] = q + h * s_.qd.at(name);
    spec.robot.joint_velocity = s_.qd;
    return std::make_unique<World>(*robot_, spec);
  }

  /// Checks one task (built for the robot's model) with step h.
  void Check(const std::function<std::unique_ptr<tasks::Task>(const RobotModel&)>& make,
             const char* what) {
    constexpr double h = 1e-5;
    auto w0 = At(0), wp = At(h), wm = At(-h);
    const RobotModel& m0 = w0->model();
    auto task = make(m0);
    const Eigen::VectorXd v = m0.generalized_velocity();
    const tasks::TaskTerms t0 = task->Evaluate(m0), tp = task->Evaluate(wp->model()),
                           tm = task->Evaluate(wm->model());
    ASSERT_EQ(t0.J.cols(), m0.nv()) << what;
    ASSERT_EQ(t0.error.size(), task->dim()) << what;
    // The base's velocity layout must match what the worlds were advanced by.
    ASSERT_LT((v.head(6) - (Eigen::VectorXd(6) << s_.w, s_.v).finished()).norm(), 1e-9);
    const Eigen::VectorXd de = (tp.error - tm.error) / (2 * h);
    const Eigen::VectorXd Jv = t0.J * v;
    EXPECT_LT((de + Jv).norm(), 1e-5 * (1 + Jv.norm()))
        << what << ": dϑ/dt " << de.transpose() << " vs −Jq̇ " << (-Jv).transpose();
    const Eigen::VectorXd dJv = (tp.J * v - tm.J * v) / (2 * h);
    EXPECT_LT((dJv - t0.JdotV).norm(), 1e-4 * (1 + dJv.norm()))
        << what << ": J̇q̇ " << t0.JdotV.transpose() << " vs FD " << dJv.transpose();
  }

  std::string Hand() const { return GetParam() == "hrp4like" ? "R_wrist" : "r_wrist"; }
  std::string Torso() const { return GetParam() == "hrp4like" ? "torso" : "WAIST_R_S"; }
  std::string Knee() const { return GetParam() == "hrp4like" ? "L_shank" : "L_KNEE_S"; }

  std::unique_ptr<RobotDescription> robot_;
  State s_;
};

TEST_P(TaskFiniteDifferences, Posture) {
  Check(
      [](const RobotModel& m) {
        return std::make_unique<tasks::PostureTask>(m, Eigen::VectorXd::Zero(m.num_joints()));
      },
      "posture");
}

TEST_P(TaskFiniteDifferences, PostureOnTheReferenceStateActsOnTheReferences) {
  // ϑ = q* − q_ref and k_v (ẋ* − q̇) = −k_v q̇_ref: the measured joints no longer enter.
  auto w = At(0);
  const RobotModel& m = w->model();
  const int n = m.num_joints();
  tasks::PostureTask task(m, Eigen::VectorXd::Constant(n, 0.2));
  task.stiffness = 9;  // k_v = 6
  const Eigen::VectorXd q_ref = Eigen::VectorXd::LinSpaced(n, -0.3, 0.3);
  const Eigen::VectorXd qd_ref = Eigen::VectorXd::LinSpaced(n, 1, -1);
  task.set_reference_state(q_ref, qd_ref);
  const tasks::TaskTerms t = task.Evaluate(m);
  EXPECT_TRUE(t.error.isApprox(Eigen::VectorXd::Constant(n, 0.2) - q_ref));
  const Eigen::VectorXd a = task.DesiredAcceleration(t, m.generalized_velocity());
  EXPECT_LT((a - (9 * t.error - 6 * qd_ref)).norm(), 1e-9);
  task.set_reference_state({}, {});  // Back to the measured state.
  EXPECT_TRUE(task.Evaluate(m).error.isApprox(Eigen::VectorXd::Constant(n, 0.2) - m.joint_q()));
}

TEST_P(TaskFiniteDifferences, Com) {
  Check(
      [](const RobotModel&) {
        return std::make_unique<tasks::ComTask>(Eigen::Vector3d(0.3, 0, 0.5));
      },
      "com");
}

TEST_P(TaskFiniteDifferences, EndEffectorPositionInASurfaceFrame) {
  // x/y of a tilted surface's frame only (§3.2.2).
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  Eigen::MatrixXd axes(2, 3);
  axes << R.col(0).transpose(), R.col(1).transpose();
  Check(
      [&](const RobotModel&) {
        return std::make_unique<tasks::PositionTask>(Hand(), Eigen::Vector3d(0.02, 0, -0.03), axes,
                                                     Eigen::Vector3d(0.5, 0.1, 0));
      },
      "position");
}

TEST_P(TaskFiniteDifferences, VectorOrientation) {
  Check(
      [&](const RobotModel&) {
        return std::make_unique<tasks::VectorOrientationTask>(Torso(), Eigen::Vector3d(0, 1, 0),
                                                              Eigen::Vector3d(1, 0, 0));
      },
      "vector orientation");
}

TEST_P(TaskFiniteDifferences, RelativeDistance) {
  Check(
      [&](const RobotModel&) {
        tasks::RelativeDistanceTask::Side a{Hand(), Eigen::Vector3d(0, 0, -0.05),
                                            Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitZ()};
        tasks::RelativeDistanceTask::Side b{Knee(), Eigen::Vector3d(0.05, 0, 0),
                                            Eigen::Vector3d(1, 0, 0.4),
                                            Eigen::Vector3d(0, -0.6, 0.8)};
        return std::make_unique<tasks::RelativeDistanceTask>(a, b);
      },
      "relative distance");
}

TEST_P(TaskFiniteDifferences, DirectionBetweenTwoBodies) {
  // Shoulder-to-wrist direction (Fig. 2.4's OP_h), across the arm's chain.
  Check(
      [&](const RobotModel&) {
        return std::make_unique<tasks::DirectionTask>(Torso(), Eigen::Vector3d(0, -0.2, 0.3),
                                                      Hand(), Eigen::Vector3d(0, 0, -0.05),
                                                      Eigen::Vector3d(0.3, 0, -1));
      },
      "direction");
}

INSTANTIATE_TEST_SUITE_P(Robots, TaskFiniteDifferences, ::testing::Values("hrp4like", "jvrc1"));

TEST(VectorOrientationTask, ErrorIsZeroWhenAligned) {
  // A direct check of Eq. 3.2 at a known orientation: the torso's y axis is the world's y axis
  // standing upright.
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  WorldSpec spec;
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0, 0, 1);
  World world(robot, spec);
  tasks::VectorOrientationTask task("torso", Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 1, 0));
  EXPECT_LT(task.Evaluate(world.model()).error.norm(), 1e-9);
  tasks::VectorOrientationTask turned("torso", Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR(turned.Evaluate(world.model()).error.norm(), std::sqrt(2.0), 1e-9);
}

TEST(Task, DesiredAccelerationOfASetPointAndOfATrajectory) {
  // Eq. 3.1 on hand-built terms: k_p ϑ − k_v J v − J̇q̇, plus k_v ẋ* + ẍ* for a trajectory.
  tasks::ComTask task(Eigen::Vector3d::Zero());
  task.stiffness = 4;  // k_v = 2√k_p = 4
  tasks::TaskTerms t;
  t.error = Eigen::Vector3d(1, 0, -1);
  t.J = Eigen::Matrix3d::Identity();
  t.JdotV = Eigen::Vector3d(0.5, 0, 0);
  const Eigen::Vector3d v(0, 2, 0);
  EXPECT_TRUE(task.DesiredAcceleration(t, v).isApprox(Eigen::Vector3d(3.5, -8, -4)));
  t.target_velocity = Eigen::Vector3d(0, 2, 1);  // tracking the velocity cancels the damping
  t.target_acceleration = Eigen::Vector3d(0, 0, -9.81);
  EXPECT_TRUE(task.DesiredAcceleration(t, v).isApprox(Eigen::Vector3d(3.5, 0, -9.81)));
}

TEST(ComTask, TrajectoryReachesTheTermsAndASetPointClearsIt) {
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  WorldSpec spec;
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0, 0, 1);
  World world(robot, spec);
  tasks::ComTask task(Eigen::Vector3d::Zero());
  task.set_trajectory(Eigen::Vector3d(0.1, 0, 0.7), Eigen::Vector3d(0.2, 0, 0),
                      Eigen::Vector3d(0, 0, -1));
  tasks::TaskTerms t = task.Evaluate(world.model());
  EXPECT_TRUE(t.error.isApprox(Eigen::Vector3d(0.1, 0, 0.7) - world.model().Com()));
  ASSERT_EQ(t.target_velocity.size(), 3);
  EXPECT_TRUE(t.target_velocity.isApprox(Eigen::Vector3d(0.2, 0, 0)));
  EXPECT_TRUE(t.target_acceleration.isApprox(Eigen::Vector3d(0, 0, -1)));
  task.set_target(Eigen::Vector3d(0.1, 0, 0.7));
  t = task.Evaluate(world.model());
  EXPECT_EQ(t.target_velocity.size(), 0);
  EXPECT_EQ(t.target_acceleration.size(), 0);
}

}  // namespace
}  // namespace ukemi
