// One test per construct of the scenario language: it parses and fills the right Scenario
// fields, in SI (docs/scenario-language.md lists the same constructs).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "dsl/materials.h"
#include "engine/robot/robot_description.h"
#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

using dsl_test::kRobotLine;
using dsl_test::MustParse;
using dsl_test::Parse;
constexpr double kDeg = std::numbers::pi / 180;

TEST(Scenario, NameFromStatementElseFileStem) {
  EXPECT_EQ(MustParse("scenario \"front \\\"fall\\\"\"\n").name, "front \"fall\"");
  dsl_test::Parsed p = Parse(kRobotLine, dsl_test::Options(), "dir/side_fall.fall");
  ASSERT_TRUE(p.scenario) << p.text();
  EXPECT_EQ(p.scenario->name, "side_fall");
  EXPECT_EQ(p.scenario->file, "dir/side_fall.fall");
  EXPECT_EQ(p.scenario->world.name, "side_fall");
}

TEST(Robot, UrdfFoundThroughSearchDirs) {
  const Scenario s = MustParse("");
  EXPECT_EQ(s.world.robot.urdf_path, dsl_test::kRobots + "/hrp4like/hrp4like.urdf");
  EXPECT_EQ(s.world.robot.where.line, 1);
  EXPECT_EQ(s.world.robot.where.column, 7);
}

TEST(Robot, UrdfRelativeToTheScenarioFile) {
  dsl_test::TempDir dir;
  dir.Write("robots/r.urdf", "<robot name='r'/>");
  const std::string scene = dir.Write("scenes/a.fall", "robot \"../robots/r.urdf\"\n");
  DiagnosticList diags;
  const auto s = ParseScenarioFile(scene, {}, diags);
  ASSERT_TRUE(s) << diags.Format();
  EXPECT_EQ(s->world.robot.urdf_path, dir.path() + "/robots/r.urdf");
}

TEST(Robot, StandsOnTheGroundByDefault) {
  const Scenario s = MustParse("");
  ASSERT_TRUE(s.world.robot.ground_clearance.has_value());
  EXPECT_EQ(*s.world.robot.ground_clearance, 0.0);
  EXPECT_EQ(s.world.robot.base_position, Eigen::Vector3d::Zero());
  EXPECT_FALSE(s.posture.has_value());
}

TEST(Robot, Posture) {
  const Scenario s = MustParse("robot posture half_sitting\n");
  ASSERT_TRUE(s.posture);
  EXPECT_EQ(s.posture->name, "half_sitting");
  EXPECT_EQ(s.posture->kind, RobotNameRef::Kind::kPosture);
  EXPECT_EQ(s.posture->where.line, 2);
  EXPECT_EQ(s.posture->where.column, 15);
  EXPECT_EQ(s.posture->source_line, "robot posture half_sitting");
}

TEST(Robot, AtWithZSetsTheBaseHeight) {
  const Scenario s = MustParse("robot at (10, -20, 790) mm\n");
  EXPECT_TRUE(s.world.robot.base_position.isApprox(Eigen::Vector3d(0.01, -0.02, 0.79)));
  EXPECT_FALSE(s.world.robot.ground_clearance.has_value());
}

TEST(Robot, AtWithoutZKeepsStandingOnTheGround) {
  const Scenario s = MustParse("robot at (1, 2) m\n");
  EXPECT_EQ(s.world.robot.base_position, Eigen::Vector3d(1, 2, 0));
  EXPECT_EQ(s.world.robot.ground_clearance, 0.0);
}

TEST(Robot, RotatedRpyOrYaw) {
  EXPECT_TRUE(MustParse("robot rotated (90, 0, 45) deg\n")
                  .world.robot.base_rpy.isApprox(Eigen::Vector3d(90 * kDeg, 0, 45 * kDeg)));
  EXPECT_TRUE(MustParse("robot rotated 0.5 rad\n")
                  .world.robot.base_rpy.isApprox(Eigen::Vector3d(0, 0, 0.5)));
}

TEST(Robot, InitialVelocities) {
  const Scenario s =
      MustParse("robot velocity (0, 0, -4.43) m/s angular velocity (0, 90, 0) deg/s\n");
  EXPECT_TRUE(s.world.robot.base_linear_velocity.isApprox(Eigen::Vector3d(0, 0, -4.43)));
  EXPECT_TRUE(s.world.robot.base_angular_velocity.isApprox(Eigen::Vector3d(0, 90 * kDeg, 0)));
}

TEST(Robot, GainScaleAndImu) {
  const Scenario s = MustParse("robot gain scale 0.5 imu chest_imu\n");
  EXPECT_EQ(s.world.robot.gain_scale, 0.5);
  EXPECT_EQ(s.world.robot.imu_frame, "chest_imu");
  ASSERT_EQ(s.robot_names.size(), 1u);
  EXPECT_EQ(s.robot_names[0].kind, RobotNameRef::Kind::kFrame);
  EXPECT_EQ(s.robot_names[0].name, "chest_imu");
}

TEST(Robot, EffortScale) {
  EXPECT_EQ(MustParse("robot effort scale 3\n").world.robot.effort_scale, 3.0);
  EXPECT_EQ(MustParse("robot gain scale 2\n").world.robot.effort_scale, 1.0);
}

TEST(Robot, Material) {
  const Material m =
      MustParse(
          "robot material rubber static friction 1.2 dynamic friction 1.1 viscous friction 0.1 s/m "
          "dissipation 0.5 s/m stiffness 2 MPa\n")
          .world.robot.material;
  EXPECT_EQ(m.static_friction, 1.2);
  EXPECT_EQ(m.dynamic_friction, 1.1);
  EXPECT_EQ(m.viscous_friction, 0.1);
  EXPECT_EQ(m.dissipation_s_per_m, 0.5);
  EXPECT_EQ(m.stiffness_pa, 2e6);
}

TEST(Joint, AngleOverridesThePosture) {
  const Scenario s = MustParse("joint R_KNEE_P = 30 deg\njoint L_KNEE_P = 0.5 rad\n");
  EXPECT_NEAR(s.joint_overrides.at("R_KNEE_P"), 30 * kDeg, 1e-15);
  EXPECT_EQ(s.joint_overrides.at("L_KNEE_P"), 0.5);
  EXPECT_NEAR(s.world.robot.posture.at("R_KNEE_P"), 30 * kDeg, 1e-15);
  ASSERT_EQ(s.robot_names.size(), 2u);
  EXPECT_EQ(s.robot_names[0].kind, RobotNameRef::Kind::kRevoluteJoint);
  EXPECT_EQ(s.robot_names[0].where.column, 7);
}

TEST(Joint, LengthForAPrismaticJoint) {
  const Scenario s = MustParse("joint slider = 25 mm\n");
  EXPECT_DOUBLE_EQ(s.joint_overrides.at("slider"), 0.025);
  EXPECT_EQ(s.robot_names[0].kind, RobotNameRef::Kind::kPrismaticJoint);
}

TEST(Joint, VelocityAndGains) {
  const Scenario s = MustParse("joint R_KNEE_P velocity 180 deg/s gains K 400 B 20\n");
  EXPECT_NEAR(s.world.robot.joint_velocity.at("R_KNEE_P"), std::numbers::pi, 1e-12);
  EXPECT_EQ(s.world.robot.gains.at("R_KNEE_P").K, 400);
  EXPECT_EQ(s.world.robot.gains.at("R_KNEE_P").B, 20);
  EXPECT_TRUE(s.joint_overrides.empty());
}

TEST(Joint, ArmatureOfARevoluteOrAPrismaticJoint) {
  const Scenario s = MustParse("joint R_KNEE_P armature 0.13 kg*m^2\njoint slider armature 2 kg\n");
  EXPECT_EQ(s.world.robot.armature.at("R_KNEE_P"), 0.13);
  EXPECT_EQ(s.world.robot.armature.at("slider"), 2.0);
  ASSERT_EQ(s.robot_names.size(), 2u);
  EXPECT_EQ(s.robot_names[0].kind, RobotNameRef::Kind::kRevoluteJoint);
  EXPECT_EQ(s.robot_names[1].kind, RobotNameRef::Kind::kPrismaticJoint);
  EXPECT_TRUE(s.joint_overrides.empty());
}

TEST(Drop, SetsTheGroundClearance) {
  const Scenario s = MustParse("drop from 1 m\n");
  EXPECT_EQ(s.world.robot.ground_clearance, 1.0);
  EXPECT_EQ(s.world.robot.base_linear_velocity, Eigen::Vector3d::Zero());
}

TEST(Drop, AfterAnExplicitHeightWins) {
  EXPECT_EQ(MustParse("robot at (0, 0, 2) m\ndrop from 50 cm\n").world.robot.ground_clearance, 0.5);
}

TEST(Ground, DefaultIsTheFirstSurface) {
  const Scenario s = MustParse("");
  ASSERT_EQ(s.world.surfaces.size(), 1u);
  EXPECT_EQ(s.world.surfaces[0].name, "ground");
  EXPECT_EQ(s.world.surfaces[0].kind, SurfaceKind::kGround);
  EXPECT_EQ(s.world.surfaces[0].height, 0.0);
}

TEST(Ground, HeightFrictionStiffnessDissipation) {
  const SurfaceSpec g = MustParse(
                            "ground height -5 cm friction 0.5 stiffness 50 kPa dissipation 2 s/m "
                            "color (0.1, 0.2, 0.3)\n")
                            .world.surfaces[0];
  EXPECT_DOUBLE_EQ(g.height, -0.05);
  EXPECT_EQ(g.material.static_friction, 0.5);
  EXPECT_EQ(g.material.dynamic_friction, 0.5);
  EXPECT_EQ(g.material.stiffness_pa, 5e4);
  EXPECT_EQ(g.material.dissipation_s_per_m, 2.0);
  EXPECT_EQ(g.rgba, Eigen::Vector4d(0.1, 0.2, 0.3, 1.0));
}

TEST(Ground, StiffnessInNewtonsPerMetreIsConverted) {
  EXPECT_EQ(MustParse("ground stiffness 3000 N/m\n").world.surfaces[0].material.stiffness_pa,
            HertzStiffnessFromLinear(3000));
}

TEST(Ground, MaterialPresetThenExplicitProperties) {
  const Material m =
      MustParse("ground friction 0.3 material concrete\n").world.surfaces[0].material;
  EXPECT_EQ(m.stiffness_pa, FindMaterialPreset("concrete")->material.stiffness_pa);
  EXPECT_EQ(m.static_friction, 0.3);
}

TEST(Ground, None) { EXPECT_TRUE(MustParse("ground none\n").world.surfaces.empty()); }

TEST(Ground, ALaterStatementOverridesOnlyWhatItSets) {
  const SurfaceSpec g =
      MustParse("ground height 1 m friction 0.5\nground friction 0.9\n").world.surfaces[0];
  EXPECT_EQ(g.height, 1.0);
  EXPECT_EQ(g.material.static_friction, 0.9);
}

TEST(Box, SizePositionRotationMaterial) {
  const Scenario s = MustParse(
      "box crate size (0.4, 0.5, 0.3) m at (1, 2, 0.15) m rotated (0, 0, 90) deg material wood\n");
  ASSERT_EQ(s.world.surfaces.size(), 2u);
  const SurfaceSpec& b = s.world.surfaces[1];
  EXPECT_EQ(b.name, "crate");
  EXPECT_EQ(b.kind, SurfaceKind::kBox);
  EXPECT_TRUE(b.size.isApprox(Eigen::Vector3d(0.4, 0.5, 0.3)));
  EXPECT_TRUE(b.position.isApprox(Eigen::Vector3d(1, 2, 0.15)));
  EXPECT_TRUE(b.R_WS.isApprox(RotationFromRpy(0, 0, std::numbers::pi / 2)));
  EXPECT_EQ(b.material.stiffness_pa, FindMaterialPreset("wood")->material.stiffness_pa);
  EXPECT_EQ(b.rgba, FindMaterialPreset("wood")->rgba);
  EXPECT_EQ(b.where.line, 2);
  EXPECT_EQ(b.where.column, 5);
}

TEST(Box, AtWithoutZRestsOnTheGround) {
  const SurfaceSpec b = MustParse(
                            "ground height 0.1 m\nbox b size (1, 1, 0.4) m at (1, 0) m "
                            "rotated 30 deg color (1, 0, 0, 0.5)\n")
                            .world.surfaces[1];
  EXPECT_TRUE(b.position.isApprox(Eigen::Vector3d(1, 0, 0.3)));
  EXPECT_TRUE(b.R_WS.isApprox(RotationFromRpy(0, 0, 30 * kDeg)));
  EXPECT_EQ(b.rgba, Eigen::Vector4d(1, 0, 0, 0.5));
}

TEST(Table, IsABoxFromTheFloorToItsTop) {
  const SurfaceSpec t =
      MustParse("table desk size (0.8, 1.2) m height 72 cm at (0.75, 0) m\n").world.surfaces[1];
  EXPECT_EQ(t.kind, SurfaceKind::kBox);
  EXPECT_TRUE(t.size.isApprox(Eigen::Vector3d(0.8, 1.2, 0.72)));
  EXPECT_TRUE(t.position.isApprox(Eigen::Vector3d(0.75, 0, 0.36)));
}

TEST(Plane, PointAndNormalizedNormal) {
  const SurfaceSpec p =
      MustParse("plane slope point (2, 0, 0) m normal (-1, 0, 1) friction 0.4\n").world.surfaces[1];
  EXPECT_EQ(p.kind, SurfaceKind::kPlane);
  EXPECT_EQ(p.position, Eigen::Vector3d(2, 0, 0));
  EXPECT_TRUE(p.normal.isApprox(Eigen::Vector3d(-1, 0, 1).normalized()));
  EXPECT_EQ(p.material.static_friction, 0.4);
}

TEST(Wall, WithoutSizeIsATiltedPlane) {
  const SurfaceSpec w =
      MustParse("wall w at (0.6, 0) m normal (-1, 0, 0) tilt 10 deg\n").world.surfaces[1];
  EXPECT_EQ(w.kind, SurfaceKind::kPlane);
  EXPECT_TRUE(w.position.isApprox(Eigen::Vector3d(0.6, 0, 0)));
  // A positive tilt turns the normal upward: the wall leans away from the robot.
  EXPECT_TRUE(w.normal.isApprox(Eigen::Vector3d(-std::cos(10 * kDeg), 0, std::sin(10 * kDeg))));
}

TEST(Wall, WithSizeIsABoxStandingOnTheFloor) {
  const SurfaceSpec w =
      MustParse("wall w at (0.5, 0, 0) m normal (-1, 0, 0) tilt 10 deg size (2, 1.5, 0.1) m\n")
          .world.surfaces[1];
  EXPECT_EQ(w.kind, SurfaceKind::kBox);
  EXPECT_TRUE(w.size.isApprox(Eigen::Vector3d(0.1, 2, 1.5)));
  EXPECT_NEAR(w.R_WS.determinant(), 1.0, 1e-12);
  // The middle of the front face's bottom edge is at `at`; the front face has the normal.
  const Eigen::Vector3d bottom_front = w.position - w.R_WS.col(2) * 0.75 + w.R_WS.col(0) * 0.05;
  EXPECT_TRUE(bottom_front.isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(w.R_WS.col(0).isApprox(w.normal));
  EXPECT_TRUE(w.normal.isApprox(Eigen::Vector3d(-std::cos(10 * kDeg), 0, std::sin(10 * kDeg))));
}

TEST(Mattress, IsASoftBox) {
  const SurfaceSpec m =
      MustParse("mattress mat size (1.4, 2.0, 0.12) m at (0.95, 0, 0.06) m stiffness 3000 N/m\n")
          .world.surfaces[1];
  EXPECT_EQ(m.kind, SurfaceKind::kBox);
  EXPECT_TRUE(m.position.isApprox(Eigen::Vector3d(0.95, 0, 0.06)));
  EXPECT_EQ(m.material.stiffness_pa, HertzStiffnessFromLinear(3000));
  EXPECT_EQ(m.material.dissipation_s_per_m,
            FindMaterialPreset("mattress")->material.dissipation_s_per_m);
}

TEST(Push, AllFields) {
  const Scenario s = MustParse(
      "simulate 3 s\npush torso at (-0.1, 0, 0.2) m force (200, 0, 0) N at 0.5 s for 200 ms\n");
  ASSERT_EQ(s.world.pushes.size(), 1u);
  const PushSpec& p = s.world.pushes[0];
  EXPECT_EQ(p.body, "torso");
  EXPECT_EQ(p.point, Eigen::Vector3d(-0.1, 0, 0.2));
  EXPECT_EQ(p.force, Eigen::Vector3d(200, 0, 0));
  EXPECT_TRUE(p.force_in_world);
  EXPECT_EQ(p.start_s, 0.5);
  EXPECT_DOUBLE_EQ(p.duration_s, 0.2);
  EXPECT_EQ(p.where.line, 3);
  ASSERT_EQ(s.robot_names.size(), 1u);
  EXPECT_EQ(s.robot_names[0].kind, RobotNameRef::Kind::kBodyOrFrame);
  EXPECT_EQ(s.robot_names[0].where.column, 6);
}

TEST(Push, InBodyFrameAtItsOrigin) {
  const PushSpec p =
      MustParse("push waist force (0, 10, 0) N in body at 1 s for 0.1 s\n").world.pushes[0];
  EXPECT_FALSE(p.force_in_world);
  EXPECT_EQ(p.point, Eigen::Vector3d::Zero());
}

TEST(Impulse, VelocityChangeOfAPoint) {
  const ImpulseSpec i =
      MustParse("impulse R_hand at (0, 0, 0.1) m velocity (0, 0, -5) m/s at 1 s\n")
          .world.impulses[0];
  EXPECT_EQ(i.body, "R_hand");
  EXPECT_EQ(i.point, Eigen::Vector3d(0, 0, 0.1));
  EXPECT_EQ(i.delta_v, Eigen::Vector3d(0, 0, -5));
  EXPECT_EQ(i.time_s, 1.0);
}

TEST(Simulate, AllSettings) {
  const SimulationSettings sim =
      MustParse(
          "simulate 1.5 s accuracy 1e-4 integrator rk_merson max step 0.5 ms record every 2 ms "
          "friction transition 0.1 m/s gravity 1 g\n")
          .world.sim;
  EXPECT_EQ(sim.duration_s, 1.5);
  EXPECT_EQ(sim.accuracy, 1e-4);
  EXPECT_EQ(sim.integrator, IntegratorKind::kRungeKuttaMerson);
  EXPECT_DOUBLE_EQ(sim.max_step_s, 0.0005);
  EXPECT_DOUBLE_EQ(sim.record_period_s, 0.002);
  EXPECT_EQ(sim.friction_transition_velocity, 0.1);
  EXPECT_EQ(sim.gravity, 9.80665);
}

TEST(Simulate, Integrators) {
  EXPECT_EQ(MustParse("simulate integrator semi_explicit_euler2\n").world.sim.integrator,
            IntegratorKind::kSemiExplicitEuler2);
  EXPECT_EQ(MustParse("simulate integrator rk3\n").world.sim.integrator,
            IntegratorKind::kRungeKutta3);
  EXPECT_EQ(MustParse("simulate integrator verlet\n").world.sim.integrator,
            IntegratorKind::kVerlet);
}

TEST(Simulate, ALaterStatementOverridesOnlyWhatItSets) {
  const SimulationSettings sim = MustParse("simulate 3 s accuracy 1e-5\nsimulate 1 s\n").world.sim;
  EXPECT_EQ(sim.duration_s, 1.0);
  EXPECT_EQ(sim.accuracy, 1e-5);
}

TEST(Camera, Follow) {
  const CameraSpec c =
      MustParse("camera follow distance 4 m azimuth 90 deg elevation 0.1 rad fov 60 deg\n")
          .video.camera;
  EXPECT_EQ(c.mode, CameraSpec::Mode::kFollow);
  EXPECT_EQ(c.distance_m, 4);
  EXPECT_NEAR(c.azimuth_rad, std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(c.elevation_rad, 0.1);
  EXPECT_NEAR(c.fov_y_rad, 60 * kDeg, 1e-15);
}

TEST(Camera, FixedLookingAt) {
  const CameraSpec c = MustParse("camera at (3, 2, 1.5) m looking at (0, 0, 0.7) m\n").video.camera;
  EXPECT_EQ(c.mode, CameraSpec::Mode::kFixed);
  EXPECT_EQ(c.position, Eigen::Vector3d(3, 2, 1.5));
  EXPECT_EQ(c.target, Eigen::Vector3d(0, 0, 0.7));
}

TEST(Video, SizeRateArrowsOverlay) {
  const VideoSpec v = MustParse("video 640x480 at 60 fps forces on overlay off\n").video;
  EXPECT_EQ(v.width, 640);
  EXPECT_EQ(v.height, 480);
  EXPECT_EQ(v.fps, 60);
  EXPECT_TRUE(v.contact_force_arrows);
  EXPECT_FALSE(v.overlay);
  const VideoSpec w = MustParse("video 1920 x 1080 at 25 Hz\n").video;
  EXPECT_EQ(w.width, 1920);
  EXPECT_EQ(w.height, 1080);
  EXPECT_EQ(w.fps, 25);
}

TEST(Snapshot, Times) {
  EXPECT_EQ(MustParse("snapshot at 0.8 s\nsnapshot at 1200 ms\n").video.snapshot_times_s,
            (std::vector<double>{0.8, 1.2}));
}

TEST(Lexical, CommentsBlankLinesAndContinuations) {
  const Scenario s = MustParse(
      "# a comment\n\n   \nsimulate 2 s   # trailing comment\n"
      "push torso force (1, 0, 0) N \\\n   at 1 s \\  # continued\n   for 0.5 s\n");
  EXPECT_EQ(s.world.sim.duration_s, 2);
  ASSERT_EQ(s.world.pushes.size(), 1u);
  EXPECT_EQ(s.world.pushes[0].duration_s, 0.5);
}

TEST(Lexical, NumberGluedToItsUnit) {
  EXPECT_DOUBLE_EQ(MustParse("simulate 1500ms\n").world.sim.duration_s, 1.5);
  EXPECT_DOUBLE_EQ(MustParse("simulate +2.5e0s\n").world.sim.duration_s, 2.5);
}

TEST(Lexical, QuotedNames) {
  const Scenario s = MustParse("push \"odd-link.1\" force (1, 0, 0) N at 1 s for 0.5 s\n");
  EXPECT_EQ(s.world.pushes[0].body, "odd-link.1");
}

}  // namespace
}  // namespace ukemi
