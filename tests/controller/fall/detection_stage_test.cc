// The detection stage on hand-built sensor readings (no robot model): what the detectors see,
// when the tilt detector fires, and the fall direction from the detecting tick on.
#include "controller/fall/detection_stage.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <stdexcept>

#include "controller/fall/environment.h"

namespace ukemi::fall {
namespace {

std::vector<PlanarSurface> GroundAndCrate() {
  SurfaceSpec ground, box;
  ground.name = "ground";
  box.name = "crate";
  box.kind = SurfaceKind::kBox;
  box.position = Eigen::Vector3d(2, 0, 0.25);
  box.size = Eigen::Vector3d(1, 1, 0.5);
  return PlanarSurfaces({ground, box});
}

SensorReadings Upright(double t) {
  SensorReadings s;
  s.t = t;
  s.com = Eigen::Vector3d(0, 0, 0.7);
  s.imu_specific_force = Eigen::Vector3d(0, 0, 9.81);
  return s;
}

/// The IMU pitched `deg` forward (about y).
Pose Pitched(double deg) {
  Pose p;
  p.R = Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return p;
}

TEST(DetectionStage, SignalsHoldTheLoadedContactsAndTheSupportUnderTheCom) {
  const std::vector<PlanarSurface> surfaces = GroundAndCrate();
  const DetectionStage stage({}, surfaces, Eigen::Vector3d(0, 0, -9.81));
  SensorReadings s = Upright(0.1);
  ContactSample heavy, light;
  heavy.point_W = Eigen::Vector3d(0.1, 0.1, 0);
  heavy.normal_force = 150;
  light.point_W = Eigen::Vector3d(0.3, 0, 0);
  light.normal_force = 0.5;  // Under 1 N: not a support.
  s.contacts = {heavy, light};
  s.com_velocity = Eigen::Vector3d(0.2, 0, 0);
  const detection::FallSignals f = stage.Signals(s);
  EXPECT_EQ(f.t, 0.1);
  ASSERT_EQ(f.support_points_W.size(), 1u);
  EXPECT_EQ(f.support_points_W[0], heavy.point_W);
  EXPECT_EQ(f.v_WCom, s.com_velocity);
  EXPECT_EQ(f.gravity_W, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(f.support_plane_point_W, surfaces[0].origin);  // The ground.
  // Standing on the crate: its top is the support plane.
  s.com = Eigen::Vector3d(2, 0, 1.2);
  const detection::FallSignals on_crate = stage.Signals(s);
  EXPECT_NEAR(on_crate.support_plane_point_W.z(), 0.5, 1e-12);
  EXPECT_NEAR(on_crate.support_plane_normal_W.z(), 1, 1e-12);
}

TEST(DetectionStage, TheTiltDetectorFiresPast15DegreesAndStartsTheFallDirection) {
  const std::vector<PlanarSurface> surfaces = GroundAndCrate();
  DetectionStage stage({}, surfaces, Eigen::Vector3d(0, 0, -9.81));
  SensorReadings s = Upright(0);
  EXPECT_FALSE(stage.Watch(s));
  s.t = 0.005;
  s.imu_pose = Pitched(10);
  EXPECT_FALSE(stage.Watch(s));
  s.t = 0.010;
  s.imu_pose = Pitched(20);
  ASSERT_TRUE(stage.Watch(s));
  ControllerLog log;
  stage.Start(s, log);
  EXPECT_EQ(stage.detection_time(), 0.010);
  ASSERT_EQ(log.events.size(), 1u);
  EXPECT_EQ(log.events[0].what.rfind("fall detected: ", 0), 0u) << log.events[0].what;
  // The CoM moves forward: d^f is +x, horizontal (Eq. 2.2).
  s.t = 0.015;
  s.com += Eigen::Vector3d(0.02, 0, -0.01);
  const detection::FallDirection& d = stage.Direction(s);
  EXPECT_EQ(d.source, detection::FallDirectionSource::kComDisplacement);
  EXPECT_NEAR((d.d_f_W - Eigen::Vector3d::UnitX()).norm(), 0, 1e-9);
}

TEST(DetectionStage, AThresholdOfItsOwnAndAnUnknownDetector) {
  const std::vector<PlanarSurface> surfaces = GroundAndCrate();
  DetectionConfig strict;
  strict.detector_threshold = 5 * M_PI / 180;  // [rad]
  DetectionStage stage(strict, surfaces, Eigen::Vector3d(0, 0, -9.81));
  SensorReadings s = Upright(0);
  s.imu_pose = Pitched(10);
  EXPECT_TRUE(stage.Watch(s));
  DetectionConfig unknown;
  unknown.detector = "sixth_sense";
  EXPECT_THROW(DetectionStage(unknown, surfaces, Eigen::Vector3d(0, 0, -9.81)),
               std::invalid_argument);
}

}  // namespace
}  // namespace ukemi::fall
