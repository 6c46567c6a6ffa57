// The armature of ukemi's patched Simbody against MuJoCo's `dof_armature` on the same URDF: a
// two-link arm (shoulder and elbow pitch, servos off) swinging under gravity. Both simulators
// integrate finely (ukemi: accuracy 1e-7; MuJoCo: RK4 at 0.1 ms), so what remains is the model.
// The same swing without armature is far off, so the check has teeth.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"

namespace ukemi::bench {
namespace {

constexpr double kShoulderArmature = 0.12, kElbowArmature = 0.1;  // [kg·m²]
constexpr double kQ0Shoulder = 0.9, kQ0Elbow = -0.6;               // [rad]
constexpr double kDuration = 2.0;                                  // [s]

std::string ArmUrdf() {
  const auto dir = std::filesystem::temp_directory_path() / "ukemi_bench_arm";
  std::filesystem::create_directories(dir);
  const auto path = dir / "arm.urdf";
  std::ofstream(path)
      << "<robot name=\"arm\">\n  <link name=\"world\"/>\n"
         "  <joint name=\"shoulder\" type=\"revolute\"><parent link=\"world\"/><child link=\"upper\"/>"
         "<origin xyz=\"0 0 1.5\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"20\"/></joint>\n"
         "  <link name=\"upper\"><inertial><origin xyz=\"0 0 -0.14\"/><mass value=\"1.2\"/>"
         "<inertia ixx=\"0.008\" ixy=\"0\" ixz=\"0\" iyy=\"0.008\" iyz=\"0\" izz=\"0.001\"/></inertial></link>\n"
         "  <joint name=\"elbow\" type=\"revolute\"><parent link=\"upper\"/><child link=\"fore\"/>"
         "<origin xyz=\"0 0 -0.28\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-3\" upper=\"3\" effort=\"50\" velocity=\"20\"/></joint>\n"
         "  <link name=\"fore\"><inertial><origin xyz=\"0 0 -0.12\"/><mass value=\"0.8\"/>"
         "<inertia ixx=\"0.004\" ixy=\"0\" ixz=\"0\" iyy=\"0.004\" iyz=\"0\" izz=\"0.0005\"/></inertial></link>\n"
         "</robot>\n";
  return path.string();
}

/// (shoulder, elbow) every 10 ms from ukemi.
std::vector<std::array<double, 2>> UkemiSwing(const std::string& urdf, bool armature) {
  const RobotDescription robot = LoadUrdf(urdf);
  WorldSpec spec;
  spec.robot.posture = {{"shoulder", kQ0Shoulder}, {"elbow", kQ0Elbow}};
  spec.robot.gains = {{"shoulder", Gains{}}, {"elbow", Gains{}}};
  if (armature) spec.robot.armature = {{"shoulder", kShoulderArmature}, {"elbow", kElbowArmature}};
  spec.sim.duration_s = kDuration;
  spec.sim.accuracy = 1e-7;
  spec.sim.record_period_s = 0.01;
  World world(robot, spec);
  const Recording rec = world.Run(nullptr);
  EXPECT_TRUE(rec.complete) << rec.failure;
  std::vector<std::array<double, 2>> out;
  for (size_t k = 0; k < rec.num_samples(); ++k)
    out.push_back({rec.Joint(rec.q, k, 0), rec.Joint(rec.q, k, 1)});
  return out;
}

std::vector<std::array<double, 2>> MujocoSwing(const std::string& urdf) {
  char error[1000] = "";
  std::unique_ptr<mjModel, void (*)(mjModel*)> m(mj_loadXML(urdf.c_str(), nullptr, error, sizeof error),
                                                 mj_deleteModel);
  EXPECT_NE(m, nullptr) << error;
  if (!m) return {};
  m->opt.integrator = mjINT_RK4;
  m->opt.timestep = 1e-4;
  const int shoulder = mj_name2id(m.get(), mjOBJ_JOINT, "shoulder");
  const int elbow = mj_name2id(m.get(), mjOBJ_JOINT, "elbow");
  EXPECT_GE(shoulder, 0);
  EXPECT_GE(elbow, 0);
  m->dof_armature[m->jnt_dofadr[shoulder]] = kShoulderArmature;
  m->dof_armature[m->jnt_dofadr[elbow]] = kElbowArmature;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m.get()), mj_deleteData);
  d->qpos[m->jnt_qposadr[shoulder]] = kQ0Shoulder;
  d->qpos[m->jnt_qposadr[elbow]] = kQ0Elbow;
  std::vector<std::array<double, 2>> out;
  for (int k = 0; k * 0.01 <= kDuration + 1e-9; ++k) {
    while (d->time < k * 0.01 - 0.5 * m->opt.timestep) mj_step(m.get(), d.get());
    out.push_back({d->qpos[m->jnt_qposadr[shoulder]], d->qpos[m->jnt_qposadr[elbow]]});
  }
  return out;
}

double MaxDifference(const std::vector<std::array<double, 2>>& a,
                     const std::vector<std::array<double, 2>>& b) {
  double worst = 0;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    for (int j = 0; j < 2; ++j) worst = std::max(worst, std::abs(a[k][j] - b[k][j]));
  return worst;
}

TEST(ArmatureVsMujoco, SwingingArmMatches) {
  const std::string urdf = ArmUrdf();
  const auto mujoco = MujocoSwing(urdf);
  const auto ukemi = UkemiSwing(urdf, true);
  const auto ukemi_bare = UkemiSwing(urdf, false);
  ASSERT_EQ(mujoco.size(), ukemi.size());
  EXPECT_LT(MaxDifference(ukemi, mujoco), 2e-3);       // [rad] over 2 s of swinging.
  EXPECT_GT(MaxDifference(ukemi_bare, mujoco), 0.2);   // Without armature: another motion.
}

}  // namespace
}  // namespace ukemi::bench
