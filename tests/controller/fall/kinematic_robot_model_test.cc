// The kinematic model the stage tests use (tests/common/kinematic_robot_model.h) against the
// Simbody model of the same robot, at a few states: every frame's pose, point Jacobians and J̇v,
// the CoM, its Jacobian and J̇v, the mass matrix, the bias and the relative positions, to 1e-9.
#include "tests/common/kinematic_robot_model.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/test_paths.h"

namespace ukemi {
namespace {

/// ‖a − b‖ within 1e-9 of the larger of 1 and ‖a‖.
template <typename A, typename B>
::testing::AssertionResult Near(const A& a, const B& b) {
  const double d = (a - b).norm(), scale = std::max(1.0, a.norm());
  if (d <= 1e-9 * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "differ by " << d << " (scale " << scale << ")";
}

/// The kinematic model at the Simbody model's state.
void Mirror(const RobotModel& simbody, const std::string& root, test::KinematicRobotModel& fake) {
  Pose base;
  base.R = simbody.FrameRotation(root);
  base.p = simbody.PointPosition(root, Eigen::Vector3d::Zero());
  fake.SetState(base, simbody.joint_q(), simbody.generalized_velocity());
}

void ExpectSameModel(const RobotModel& simbody, const test::KinematicRobotModel& fake) {
  ASSERT_EQ(fake.nv(), simbody.nv());
  EXPECT_EQ(fake.joint_velocity_offset(), simbody.joint_velocity_offset());
  EXPECT_EQ(fake.joint_names(), simbody.joint_names());
  EXPECT_EQ(fake.joint_lower(), simbody.joint_lower());
  EXPECT_EQ(fake.joint_upper(), simbody.joint_upper());
  EXPECT_EQ(fake.joint_effort(), simbody.joint_effort());
  EXPECT_NEAR(fake.total_mass(), simbody.total_mass(), 1e-12);
  const Eigen::Vector3d p(0.03, -0.02, 0.05);
  Eigen::MatrixXd J_sim(3, simbody.nv()), J_fake(3, fake.nv());
  for (const NamedFrame& frame : fake.description().frames) {
    const FrameId fs = simbody.FindFrame(frame.name), ff = fake.FindFrame(frame.name);
    ASSERT_TRUE(fs.valid() && ff.valid()) << frame.name;
    EXPECT_TRUE(Near(simbody.CalcPointPosition(fs, p), fake.CalcPointPosition(ff, p)))
        << frame.name;
    EXPECT_TRUE(Near(simbody.CalcFrameRotation(fs), fake.CalcFrameRotation(ff))) << frame.name;
    simbody.CalcPointJacobian(fs, p, J_sim);
    fake.CalcPointJacobian(ff, p, J_fake);
    EXPECT_TRUE(Near(J_sim, J_fake)) << frame.name;
    EXPECT_TRUE(Near(simbody.CalcPointJdotV(fs, p), fake.CalcPointJdotV(ff, p))) << frame.name;
  }
  EXPECT_FALSE(fake.FindFrame("no_such_frame").valid());
  EXPECT_TRUE(Near(simbody.Com(), fake.Com()));
  EXPECT_TRUE(Near(simbody.ComJacobian(), fake.ComJacobian()));
  EXPECT_TRUE(Near(simbody.ComJdotV(), fake.ComJdotV()));
  EXPECT_TRUE(Near(simbody.MassMatrix(), fake.MassMatrix()));
  EXPECT_TRUE(Near(simbody.Bias(), fake.Bias()));
  const Eigen::VectorXd q = simbody.joint_q().reverse();
  EXPECT_TRUE(Near(simbody.RelativePointPositionAt(q, "L_hand", p, "torso"),
                   fake.RelativePointPositionAt(q, "L_hand", p, "torso")));
}

class KinematicRobotModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new RobotDescription(LoadUrdf(test::Hrp4likeUrdf())); }
  static void TearDownTestSuite() { delete robot_; }
  static RobotDescription* robot_;
};
RobotDescription* KinematicRobotModelTest::robot_ = nullptr;

TEST_F(KinematicRobotModelTest, MatchesSimbodyStandingAtRest) {
  WorldSpec spec;
  spec.surfaces.push_back(SurfaceSpec{});
  spec.robot.posture =
      LoadPosture(test::SourceDir() + "/robots/hrp4like/half_sitting.txt", *robot_);
  const World world(*robot_, spec);
  test::KinematicRobotModel fake(*robot_, spec.sim.gravity);
  Mirror(world.model(), robot_->bodies.front().name, fake);
  ExpectSameModel(world.model(), fake);
}

TEST_F(KinematicRobotModelTest, MatchesSimbodyAtRandomMovingStates) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int k = 0; k < 3; ++k) {
    WorldSpec spec;
    spec.robot.ground_clearance = std::nullopt;
    spec.robot.base_position = Eigen::Vector3d(unit(rng), unit(rng), 1 + unit(rng));
    spec.robot.base_rpy = Eigen::Vector3d(unit(rng), unit(rng), 3 * unit(rng));
    spec.robot.base_linear_velocity = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    spec.robot.base_angular_velocity = 2 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    for (const BodyDescription& b : robot_->bodies) {
      if (b.joint.type == JointType::kFree || b.joint.type == JointType::kWeld) continue;
      const double lo = b.joint.has_limits ? b.joint.lower : -M_PI;
      const double hi = b.joint.has_limits ? b.joint.upper : M_PI;
      spec.robot.posture[b.joint.name] = lo + (hi - lo) * 0.5 * (1 + unit(rng));
      spec.robot.joint_velocity[b.joint.name] = 3 * unit(rng);
    }
    const World world(*robot_, spec);
    test::KinematicRobotModel fake(*robot_, spec.sim.gravity);
    Mirror(world.model(), robot_->bodies.front().name, fake);
    SCOPED_TRACE(k);
    EXPECT_TRUE(
        Near(world.model().generalized_velocity().head<3>(), spec.robot.base_angular_velocity));
    ExpectSameModel(world.model(), fake);
  }
}

}  // namespace
}  // namespace ukemi
