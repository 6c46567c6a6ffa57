// The controller's model interface against finite differences of the simulated motion and
// against the equations of motion (H v̇ + c = τ in free flight).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/world_fixtures.h"

namespace ukemi {
namespace {

struct Snapshot {
  double t;
  Eigen::VectorXd v;
  Eigen::Vector3d p_wrist, Jv_wrist, com, Jv_com, jdotv_wrist;
  Eigen::MatrixXd H;
  Eigen::VectorXd c;
  double mass;
};

/// Records the model at every tick; servos off (K = B = 0).
class ModelRecorder : public ControlHook {
 public:
  void Tick(const SensorReadings& in, const RobotModel& m, ServoCommand& cmd) override {
    cmd.K.setZero();
    cmd.B.setZero();
    Snapshot s;
    s.t = in.t;
    s.v = m.generalized_velocity();
    const Eigen::Vector3d p(0.02, 0.01, -0.03);
    s.p_wrist = m.PointPosition("R_wrist", p);
    s.Jv_wrist = m.PointJacobian("R_wrist", p) * s.v;
    s.jdotv_wrist = m.PointJdotV("R_wrist", p);
    s.com = m.Com();
    s.Jv_com = m.ComJacobian() * s.v;
    s.H = m.MassMatrix();
    s.c = m.Bias();
    s.mass = m.total_mass();
    snaps.push_back(s);
  }
  std::vector<Snapshot> snaps;
};

class RobotModelTest : public ::testing::Test {
 protected:
  Recording Fly(double gravity) {
    const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
    WorldSpec spec;  // Free flight: no surfaces.
    spec.sim.gravity = gravity;
    spec.sim.duration_s = 0.05;
    spec.sim.control_period_s = 0.001;
    spec.sim.accuracy = 1e-6;
    spec.sim.integrator = IntegratorKind::kRungeKuttaMerson;
    spec.robot.ground_clearance.reset();
    spec.robot.base_position = Eigen::Vector3d(0, 0, 1);
    spec.robot.base_angular_velocity = Eigen::Vector3d(0.3, -0.2, 0.5);
    spec.robot.base_linear_velocity = Eigen::Vector3d(0.1, 0.0, 0.2);
    spec.robot.joint_velocity = {{"R_SHOULDER_P", 1.0}, {"R_ELBOW_P", -0.8}, {"CHEST_Y", 0.4},
                                 {"L_KNEE_P", 0.6}, {"R_WRIST_Y", 0.7}};
    // Every joint inside its limits (knees: 0.7° lower stop), so that no stop force acts.
    spec.robot.posture = {{"R_ELBOW_P", -0.5}, {"L_KNEE_P", 0.4}, {"R_KNEE_P", 0.3}, {"R_SHOULDER_R", -0.3}};
    World world(robot, spec);
    return world.Run(&rec_);
  }
  ModelRecorder rec_;
};

TEST_F(RobotModelTest, JacobiansMatchFiniteDifferencesOfTheMotion) {
  const Recording run = Fly(0.0);
  ASSERT_TRUE(run.complete) << run.failure;
  const auto& s = rec_.snaps;
  ASSERT_GT(s.size(), 10u);
  for (size_t k = 1; k + 1 < s.size(); ++k) {
    const double h2 = s[k + 1].t - s[k - 1].t;
    const Eigen::Vector3d v_fd = (s[k + 1].p_wrist - s[k - 1].p_wrist) / h2;
    EXPECT_LT((v_fd - s[k].Jv_wrist).norm(), 1e-4 * (1 + s[k].Jv_wrist.norm())) << k;
    const Eigen::Vector3d com_fd = (s[k + 1].com - s[k - 1].com) / h2;
    EXPECT_LT((com_fd - s[k].Jv_com).norm(), 1e-5) << k;
  }
  // CoM Jacobian times v equals Simbody's own linear momentum / mass.
  EXPECT_LT((s.front().Jv_com * s.front().mass - run.linear_momentum.front()).norm(), 1e-9);
}

TEST_F(RobotModelTest, EquationsOfMotionHoldInFreeFlight) {
  const Recording run = Fly(9.81);
  ASSERT_TRUE(run.complete) << run.failure;
  const auto& s = rec_.snaps;
  for (size_t k = 1; k + 1 < s.size(); ++k) {
    const double h2 = s[k + 1].t - s[k - 1].t;
    const Eigen::VectorXd vdot = (s[k + 1].v - s[k - 1].v) / h2;
    const Eigen::VectorXd residual = s[k].H * vdot + s[k].c;  // No applied forces: = 0.
    EXPECT_LT(residual.norm(), 1e-3 * (1 + s[k].c.norm())) << k;
  }
  // The mass matrix is symmetric positive definite and its base block holds the total mass.
  const Eigen::MatrixXd& H = s.front().H;
  EXPECT_LT((H - H.transpose()).norm(), 1e-9);
  EXPECT_NEAR(H(3, 3), s.front().mass, 1e-9);
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(H).info(), Eigen::Success);
}

}  // namespace
}  // namespace ukemi
