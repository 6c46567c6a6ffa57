// SimbodyRobotModel's own kinematics and dynamics (composite-rigid-body mass matrix, Newton-Euler
// bias, axis Jacobians, cached Coriolis accelerations) against Simbody's matrix calls at moving
// states: floating bases with armature (hrp4like, JVRC-1), a fixed base, a prismatic joint.
#include <gtest/gtest.h>

#include <random>

#include "engine/model/simbody_robot_model_internal.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/test_paths.h"

namespace ukemi {
namespace {

Eigen::MatrixXd ToEigen(const SimTK::Matrix& m) {
  Eigen::MatrixXd out(m.nrow(), m.ncol());
  for (int i = 0; i < m.nrow(); ++i)
    for (int j = 0; j < m.ncol(); ++j) out(i, j) = m(i, j);
  return out;
}
Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Vec3 ToSimTK(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

/// Relative difference, against the larger norm (at least 1).
double Diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max({1.0, a.norm(), b.norm()});
}

/// At every tick, each query against the Simbody call it replaces.
class Comparer : public ControlHook {
 public:
  Comparer(const RobotDescription& robot, double gravity) : robot_(robot), gravity_(gravity) {}
  void Tick(const SensorReadings&, const RobotModel& m, ServoCommand& cmd) override {
    cmd.K.setZero();
    cmd.B.setZero();
    const auto& model = dynamic_cast<const SimbodyRobotModel&>(m);
    const SimTK::SimbodyMatterSubsystem& matter = model.matter();
    const SimTK::State& s = model.state();
    ++ticks;
    SimTK::Matrix M;
    matter.calcM(s, M);
    Eigen::MatrixXd H;
    m.CalcMassMatrix(H);
    worst_mass = std::max(worst_mass, Diff(H, ToEigen(M)));

    SimTK::Vector_<SimTK::SpatialVec> forces(matter.getNumBodies(),
                                             SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    for (size_t b = 0; b < robot_.bodies.size(); ++b) {
      const SimTK::MobilizedBody& mb = Mobod(matter, static_cast<int>(b));
      const SimTK::Vec3 f(0, 0, -robot_.bodies[b].mass * gravity_);
      const SimTK::Vec3 r = mb.getBodyRotation(s) * ToSimTK(robot_.bodies[b].com);
      forces[mb.getMobilizedBodyIndex()] = SimTK::SpatialVec(r % f, f);
    }
    SimTK::Vector residual;
    matter.calcResidualForceIgnoringConstraints(s, SimTK::Vector(), forces, SimTK::Vector(),
                                                residual);
    Eigen::VectorXd c;
    m.CalcBias(c);
    worst_bias = std::max(worst_bias, Diff(c, ToEigen(SimTK::Matrix(residual))));

    Eigen::MatrixXd J(3, m.nv()), Jcom_ref = Eigen::MatrixXd::Zero(3, m.nv());
    Eigen::Vector3d jdv_com_ref = Eigen::Vector3d::Zero();
    for (const NamedFrame& f : robot_.frames) {
      const Eigen::Vector3d p_F(0.03, -0.02, 0.05);
      const SimTK::Vec3 station = ToSimTK(f.X_BF * p_F);
      const SimTK::MobilizedBodyIndex mbx = Mobod(matter, f.body).getMobilizedBodyIndex();
      SimTK::Matrix JS;
      matter.calcStationJacobian(s, mbx, station, JS);
      m.CalcPointJacobian(m.RequireFrame(f.name), p_F, J);
      worst_jacobian = std::max(worst_jacobian, Diff(J, ToEigen(JS)));
      const Eigen::Vector3d jdv = ToEigen(matter.calcBiasForStationJacobian(s, mbx, station));
      worst_jdotv = std::max(worst_jdotv, Diff(m.CalcPointJdotV(m.RequireFrame(f.name), p_F), jdv));
    }
    for (size_t b = 0; b < robot_.bodies.size(); ++b) {
      const SimTK::MobilizedBodyIndex mbx =
          Mobod(matter, static_cast<int>(b)).getMobilizedBodyIndex();
      const SimTK::Vec3 com = ToSimTK(robot_.bodies[b].com);
      SimTK::Matrix JS;
      matter.calcStationJacobian(s, mbx, com, JS);
      const double w = robot_.bodies[b].mass / m.total_mass();
      Jcom_ref += w * ToEigen(JS);
      jdv_com_ref += w * ToEigen(matter.calcBiasForStationJacobian(s, mbx, com));
    }
    m.CalcComJacobian(J);
    worst_com_jacobian = std::max(worst_com_jacobian, Diff(J, Jcom_ref));
    worst_com_jdotv = std::max(worst_com_jdotv, Diff(m.ComJdotV(), jdv_com_ref));
    const SimTK::Vector& u = s.getU();
    for (int i = 0; i < m.nv(); ++i) EXPECT_EQ(m.generalized_velocity()(i), u[i]);
  }
  int ticks = 0;
  double worst_mass = 0, worst_bias = 0, worst_jacobian = 0, worst_jdotv = 0,
         worst_com_jacobian = 0, worst_com_jdotv = 0;

 private:
  /// Body b's mobilized body: bodies are added to the matter in robot order after Ground.
  static const SimTK::MobilizedBody& Mobod(const SimTK::SimbodyMatterSubsystem& matter, int b) {
    return matter.getMobilizedBody(SimTK::MobilizedBodyIndex(b + 1));
  }
  const RobotDescription& robot_;
  double gravity_;
};

/// Runs `robot` for 0.05 s with the servos off from a random moving state and compares.
void ExpectMatchesSimbody(const RobotDescription& robot, unsigned seed,
                          std::map<std::string, double> armature = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  WorldSpec spec;  // Free flight (or a fixed base in the air): no surfaces.
  spec.sim.gravity = 9.81;
  spec.sim.duration_s = 0.05;
  spec.sim.control_period_s = 0.005;
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0.3, -0.2, 1.2);
  spec.robot.base_angular_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
  spec.robot.base_linear_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
  for (const BodyDescription& b : robot.bodies) {
    const JointDescription& j = b.joint;
    if (j.type == JointType::kFree || j.type == JointType::kWeld) continue;
    const double lo = j.has_limits ? j.lower : -1, hi = j.has_limits ? j.upper : 1;
    spec.robot.posture[j.name] = lo + (hi - lo) * (0.3 + 0.4 * (u(rng) + 1) / 2);
    spec.robot.joint_velocity[j.name] = 2 * u(rng);
  }
  spec.robot.armature = std::move(armature);
  World world(robot, spec);
  Comparer compare(robot, spec.sim.gravity);
  const Recording run = world.Run(&compare);
  ASSERT_TRUE(run.complete) << run.failure;
  EXPECT_GE(compare.ticks, 10);
  EXPECT_LT(compare.worst_mass, 1e-14);
  EXPECT_LT(compare.worst_bias, 1e-14);
  EXPECT_LT(compare.worst_jacobian, 1e-14);
  EXPECT_LT(compare.worst_jdotv, 1e-14);
  EXPECT_LT(compare.worst_com_jacobian, 1e-14);
  EXPECT_LT(compare.worst_com_jdotv, 1e-14);
}

TEST(SimbodyRobotModel, MatchesSimbodyOnHrp4likeWithArmature) {
  ExpectMatchesSimbody(LoadUrdf(test::Hrp4likeUrdf()), 1,
                       {{"R_KNEE_P", 0.4}, {"L_HIP_Y", 0.1}, {"CHEST_Y", 0.05}});
}

TEST(SimbodyRobotModel, MatchesSimbodyOnJvrc1) {
  ExpectMatchesSimbody(LoadUrdf(test::Jvrc1Urdf()), 2);
}

TEST(SimbodyRobotModel, MatchesSimbodyOnAFixedBaseWithAPrismaticJoint) {
  const std::string inertial =
      "<inertial><origin xyz=\"0.1 0.02 -0.03\"/><mass value=\"1.5\"/>"
      "<inertia ixx=\"0.01\" ixy=\"0.001\" ixz=\"0\" iyy=\"0.02\" iyz=\"0.002\" izz=\"0.015\"/>"
      "</inertial>";
  const std::string urdf = test::WriteTempFile(
      "slider_arm.urdf",
      "<robot name=\"slider_arm\"><link name=\"world\"/>"
      "<link name=\"carriage\">" +
          inertial +
          "</link>"
          "<link name=\"upper\">" +
          inertial +
          "</link>"
          "<link name=\"lower\">" +
          inertial +
          "</link>"
          "<joint name=\"slide\" type=\"prismatic\"><parent link=\"world\"/><child "
          "link=\"carriage\"/>"
          "<origin xyz=\"0 0 1\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"1 1 0\"/>"
          "<limit lower=\"-1\" upper=\"1\" effort=\"100\" velocity=\"2\"/></joint>"
          "<joint name=\"shoulder\" type=\"revolute\"><parent link=\"carriage\"/><child "
          "link=\"upper\"/>"
          "<origin xyz=\"0.1 0 0.2\" rpy=\"0 0.4 0\"/><axis xyz=\"0 1 0\"/>"
          "<limit lower=\"-2\" upper=\"2\" effort=\"50\" velocity=\"3\"/></joint>"
          "<joint name=\"elbow\" type=\"revolute\"><parent link=\"upper\"/><child link=\"lower\"/>"
          "<origin xyz=\"0.3 0.05 0\"/><axis xyz=\"0.3 0 1\"/>"
          "<limit lower=\"-2\" upper=\"2\" effort=\"30\" velocity=\"3\"/></joint></robot>");
  const RobotDescription robot = LoadUrdf(urdf);
  ASSERT_TRUE(robot.fixed_base);
  ExpectMatchesSimbody(robot, 3, {{"elbow", 0.2}});
}

}  // namespace
}  // namespace ukemi
