// `--set KEY=VALUE` and `--strategy`: every key of docs/scenario-language.md changes the right
// field, values are written (and checked) as in a scenario file.
#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "dsl/materials.h"
#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

const char* kBase =
    "robot \"hrp4like/hrp4like.urdf\"\n"
    "box crate size (1, 1, 1) m at (3, 0) m\n"
    "table desk size (1, 1) m height 0.7 m at (-3, 0) m\n"
    "plane slope point (0, 5, 0) m normal (0, -1, 1)\n"
    "wall panel at (0, -5) m normal (0, 1, 0)\n"
    "mattress mat size (1, 1, 0.1) m at (6, 0) m\n"
    "push torso force (1, 0, 0) N at 1 s for 0.1 s\n"
    "push waist force (0, 1, 0) N at 2 s for 0.1 s\n"
    "impulse R_hand velocity (0, 0, -1) m/s at 1 s\n"
    "snapshot at 1 s\n";

Scenario With(const std::string& key, const std::string& value) {
  ParseOptions o = dsl_test::Options();
  o.overrides = {{key, value}};
  const dsl_test::Parsed p = dsl_test::Parse(kBase, o);
  EXPECT_TRUE(p.scenario) << key << "=" << value << "\n" << p.text();
  EXPECT_EQ(p.text(), "") << key;
  return p.scenario ? *p.scenario : Scenario{};
}

const SurfaceSpec& Surface(const Scenario& s, const std::string& name) {
  for (const SurfaceSpec& x : s.world.surfaces)
    if (x.name == name) return x;
  static const SurfaceSpec kNone;
  ADD_FAILURE() << "no surface " << name;
  return kNone;
}

struct Case {
  std::string key, value;
  std::function<void(const Scenario&)> check;
};

std::vector<Case> Cases() {
  return {
      {"scenario.name", "renamed", [](const Scenario& s) { EXPECT_EQ(s.name, "renamed"); }},
      {"robot.urdf", "pendulum_2dof/pendulum_2dof.urdf",
       [](const Scenario& s) {
         EXPECT_EQ(s.world.robot.urdf_path,
                   dsl_test::kRobots + "/pendulum_2dof/pendulum_2dof.urdf");
       }},
      {"robot.posture", "half_sitting",
       [](const Scenario& s) { EXPECT_EQ(s.posture->name, "half_sitting"); }},
      {"robot.at", "(1, 2, 3) m",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.base_position, Eigen::Vector3d(1, 2, 3)); }},
      {"robot.rotated", "90 deg",
       [](const Scenario& s) { EXPECT_NEAR(s.world.robot.base_rpy.z(), 90 * kDeg, 1e-15); }},
      {"robot.velocity", "(0, 0, -1) m/s",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.base_linear_velocity.z(), -1); }},
      {"robot.angular_velocity", "(1, 0, 0) rad/s",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.base_angular_velocity.x(), 1); }},
      {"robot.gain_scale", "0.25",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.gain_scale, 0.25); }},
      {"robot.imu", "torso",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.imu_frame, "torso"); }},
      {"robot.material", "rubber",
       [](const Scenario& s) {
         EXPECT_EQ(s.world.robot.material.stiffness_pa,
                   FindMaterialPreset("rubber")->material.stiffness_pa);
       }},
      {"robot.friction", "0.3",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.material.static_friction, 0.3); }},
      {"robot.static_friction", "0.95",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.material.static_friction, 0.95); }},
      {"robot.dynamic_friction", "0.2",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.material.dynamic_friction, 0.2); }},
      {"robot.viscous_friction", "0.1 s/m",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.material.viscous_friction, 0.1); }},
      {"robot.stiffness", "1 MPa",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.material.stiffness_pa, 1e6); }},
      {"robot.dissipation", "3 s/m",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.material.dissipation_s_per_m, 3); }},
      {"joint.R_KNEE_P", "30 deg",
       [](const Scenario& s) { EXPECT_NEAR(s.joint_overrides.at("R_KNEE_P"), 30 * kDeg, 1e-15); }},
      {"joint.R_KNEE_P.angle", "0.5 rad",
       [](const Scenario& s) { EXPECT_EQ(s.joint_overrides.at("R_KNEE_P"), 0.5); }},
      {"joint.R_KNEE_P.velocity", "1 rad/s",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.joint_velocity.at("R_KNEE_P"), 1); }},
      {"joint.R_KNEE_P.gains", "K 100 B 5",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.gains.at("R_KNEE_P").K, 100); }},
      {"drop.height", "0.5 m",
       [](const Scenario& s) { EXPECT_EQ(s.world.robot.ground_clearance, 0.5); }},
      {"ground.height", "-1 cm",
       [](const Scenario& s) { EXPECT_DOUBLE_EQ(s.world.surfaces[0].height, -0.01); }},
      {"ground.friction", "0.5",
       [](const Scenario& s) { EXPECT_EQ(s.world.surfaces[0].material.static_friction, 0.5); }},
      {"ground.material", "foam",
       [](const Scenario& s) {
         EXPECT_EQ(s.world.surfaces[0].material.stiffness_pa,
                   FindMaterialPreset("foam")->material.stiffness_pa);
       }},
      {"ground.stiffness", "3000 N/m",
       [](const Scenario& s) {
         EXPECT_EQ(s.world.surfaces[0].material.stiffness_pa, HertzStiffnessFromLinear(3000));
       }},
      {"ground.dissipation", "0.5 s/m",
       [](const Scenario& s) { EXPECT_EQ(s.world.surfaces[0].material.dissipation_s_per_m, 0.5); }},
      {"ground.static_friction", "1",
       [](const Scenario& s) { EXPECT_EQ(s.world.surfaces[0].material.static_friction, 1); }},
      {"ground.dynamic_friction", "0.1",
       [](const Scenario& s) { EXPECT_EQ(s.world.surfaces[0].material.dynamic_friction, 0.1); }},
      {"ground.viscous_friction", "0.2 s/m",
       [](const Scenario& s) { EXPECT_EQ(s.world.surfaces[0].material.viscous_friction, 0.2); }},
      {"ground.color", "(1, 0, 0)",
       [](const Scenario& s) { EXPECT_EQ(s.world.surfaces[0].rgba.x(), 1); }},
      {"box.crate.at", "(4, 0, 0.5) m",
       [](const Scenario& s) { EXPECT_EQ(Surface(s, "crate").position.x(), 4); }},
      {"box.1.size", "(2, 2, 2) m",
       [](const Scenario& s) { EXPECT_EQ(Surface(s, "crate").size.x(), 2); }},
      {"box.crate.rotated", "(0, 0, 10) deg",
       [](const Scenario& s) { EXPECT_FALSE(Surface(s, "crate").R_WS.isIdentity()); }},
      {"box.crate.friction", "0.1",
       [](const Scenario& s) { EXPECT_EQ(Surface(s, "crate").material.static_friction, 0.1); }},
      {"table.desk.height", "0.9 m",
       [](const Scenario& s) { EXPECT_EQ(Surface(s, "desk").size.z(), 0.9); }},
      {"plane.slope.normal", "(0, 0, 1)",
       [](const Scenario& s) { EXPECT_EQ(Surface(s, "slope").normal, Eigen::Vector3d::UnitZ()); }},
      {"wall.panel.tilt", "10 deg",
       [](const Scenario& s) { EXPECT_GT(Surface(s, "panel").normal.z(), 0.17); }},
      {"mattress.mat.stiffness", "5000 N/m",
       [](const Scenario& s) {
         EXPECT_EQ(Surface(s, "mat").material.stiffness_pa, HertzStiffnessFromLinear(5000));
       }},
      {"push.1.start", "0.6 s",
       [](const Scenario& s) { EXPECT_EQ(s.world.pushes[0].start_s, 0.6); }},
      {"push.2.duration", "50 ms",
       [](const Scenario& s) { EXPECT_DOUBLE_EQ(s.world.pushes[1].duration_s, 0.05); }},
      {"push.1.force", "(300, 0, 0) N",
       [](const Scenario& s) { EXPECT_EQ(s.world.pushes[0].force.x(), 300); }},
      {"push.1.point", "(0, 0, 0.3) m",
       [](const Scenario& s) { EXPECT_EQ(s.world.pushes[0].point.z(), 0.3); }},
      {"push.1.frame", "body",
       [](const Scenario& s) { EXPECT_FALSE(s.world.pushes[0].force_in_world); }},
      {"push.1.body", "head", [](const Scenario& s) { EXPECT_EQ(s.world.pushes[0].body, "head"); }},
      {"impulse.1.velocity", "(0, 0, -5) m/s",
       [](const Scenario& s) { EXPECT_EQ(s.world.impulses[0].delta_v.z(), -5); }},
      {"impulse.1.time", "1.5 s",
       [](const Scenario& s) { EXPECT_EQ(s.world.impulses[0].time_s, 1.5); }},
      {"impulse.1.point", "(0, 0, 0.1) m",
       [](const Scenario& s) { EXPECT_EQ(s.world.impulses[0].point.z(), 0.1); }},
      {"impulse.1.body", "L_hand",
       [](const Scenario& s) { EXPECT_EQ(s.world.impulses[0].body, "L_hand"); }},
      {"controller.strategy", "stiff",
       [](const Scenario& s) {
         EXPECT_EQ(s.controller.strategy, "stiff");
         EXPECT_EQ(s.controller.where.file, "--set");
       }},
      {"strategy", "stiff", [](const Scenario& s) { EXPECT_EQ(s.controller.strategy, "stiff"); }},
      {"controller.period", "2 ms",
       [](const Scenario& s) { EXPECT_DOUBLE_EQ(s.world.sim.control_period_s, 0.002); }},
      {"controller.detect", "com > 5 cm",
       [](const Scenario& s) { EXPECT_EQ(s.controller.detect_rule, "com"); }},
      {"controller.landing", "off",
       [](const Scenario& s) { EXPECT_FALSE(s.controller.landing_search); }},
      {"controller.weight", "posture 2",
       [](const Scenario& s) { EXPECT_EQ(s.controller.task_weights.at("posture"), 2); }},
      {"controller.stiffness", "com 30",
       [](const Scenario& s) { EXPECT_EQ(s.controller.task_stiffness.at("com"), 30); }},
      {"controller.mpc_horizon", "10",
       [](const Scenario& s) { EXPECT_EQ(s.controller.mpc_horizon, 10); }},
      {"controller.mpc_step", "10 ms",
       [](const Scenario& s) { EXPECT_DOUBLE_EQ(s.controller.mpc_step_s, 0.01); }},
      {"controller.anticipation", "off",
       [](const Scenario& s) { EXPECT_FALSE(s.controller.impact_anticipation); }},
      {"duration", "5s", [](const Scenario& s) { EXPECT_EQ(s.world.sim.duration_s, 5); }},
      {"simulate.duration", "4 s", [](const Scenario& s) { EXPECT_EQ(s.world.sim.duration_s, 4); }},
      {"simulate.accuracy", "1e-4",
       [](const Scenario& s) { EXPECT_EQ(s.world.sim.accuracy, 1e-4); }},
      {"simulate.integrator", "rk3",
       [](const Scenario& s) { EXPECT_EQ(s.world.sim.integrator, IntegratorKind::kRungeKutta3); }},
      {"simulate.max_step", "0.1 ms",
       [](const Scenario& s) { EXPECT_DOUBLE_EQ(s.world.sim.max_step_s, 1e-4); }},
      {"simulate.record_every", "5 ms",
       [](const Scenario& s) { EXPECT_DOUBLE_EQ(s.world.sim.record_period_s, 0.005); }},
      {"simulate.friction_transition", "0.01 m/s",
       [](const Scenario& s) { EXPECT_EQ(s.world.sim.friction_transition_velocity, 0.01); }},
      {"simulate.gravity", "0 m/s^2", [](const Scenario& s) { EXPECT_EQ(s.world.sim.gravity, 0); }},
      {"camera.distance", "4 m",
       [](const Scenario& s) { EXPECT_EQ(s.video.camera.distance_m, 4); }},
      {"camera.azimuth", "0 deg",
       [](const Scenario& s) { EXPECT_EQ(s.video.camera.azimuth_rad, 0); }},
      {"camera.elevation", "45 deg",
       [](const Scenario& s) { EXPECT_NEAR(s.video.camera.elevation_rad, 45 * kDeg, 1e-15); }},
      {"camera.fov", "30 deg",
       [](const Scenario& s) { EXPECT_NEAR(s.video.camera.fov_y_rad, 30 * kDeg, 1e-15); }},
      {"camera.at", "(5, 0, 1) m",
       [](const Scenario& s) { EXPECT_EQ(s.video.camera.mode, CameraSpec::Mode::kFixed); }},
      {"camera.looking_at", "(0, 0, 1) m",
       [](const Scenario& s) { EXPECT_EQ(s.video.camera.target.z(), 1); }},
      {"video.size", "640x360", [](const Scenario& s) { EXPECT_EQ(s.video.height, 360); }},
      {"video.fps", "60 fps", [](const Scenario& s) { EXPECT_EQ(s.video.fps, 60); }},
      {"video.forces", "on", [](const Scenario& s) { EXPECT_TRUE(s.video.contact_force_arrows); }},
      {"video.overlay", "off", [](const Scenario& s) { EXPECT_FALSE(s.video.overlay); }},
      {"snapshot.1.time", "2 s",
       [](const Scenario& s) { EXPECT_EQ(s.video.snapshot_times_s.at(0), 2); }},
  };
}

TEST(Set, EveryKey) {
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.key + "=" + c.value);
    c.check(With(c.key, c.value));
  }
}

TEST(Set, AppliesInOrderAfterTheFile) {
  ParseOptions o = dsl_test::Options();
  o.overrides = {{"simulate.duration", "2 s"}, {"duration", "4 s"}};
  const dsl_test::Parsed p = dsl_test::Parse(dsl_test::kRobotLine + "simulate 1 s\n", o);
  ASSERT_TRUE(p.scenario) << p.text();
  EXPECT_EQ(p.scenario->world.sim.duration_s, 4);
}

TEST(Set, ChangedValuesAreCheckedLikeTheFile) {
  ParseOptions o = dsl_test::Options();
  o.overrides = {{"push.1.start", "0.5 s"}, {"duration", "1 s"}};
  const dsl_test::Parsed p =
      dsl_test::Parse(dsl_test::kRobotLine + "push torso force (1, 0, 0) N at 2 s for 0.1 s\n", o);
  EXPECT_TRUE(p.scenario) << p.text();
}

TEST(Strategy, ReplacesTheScenarios) {
  ParseOptions o = dsl_test::Options();
  o.strategy = "stiff";
  const dsl_test::Parsed p = dsl_test::Parse(dsl_test::kRobotLine + "controller none\n", o);
  ASSERT_TRUE(p.scenario) << p.text();
  EXPECT_EQ(p.scenario->controller.strategy, "stiff");
  EXPECT_EQ(p.scenario->controller.where.file, "--strategy");
}

}  // namespace
}  // namespace ukemi
