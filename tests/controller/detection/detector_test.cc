#include "controller/detection/detector.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace ukemi::detection {
namespace {

using V3 = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Standing on two feet: a 0.2 m (x) × 0.3 m (y) polygon around the origin, CoM at 0.8 m.
FallSignals Standing(double t = 0.0) {
  FallSignals s;
  s.t = t;
  s.p_WCom = V3(0, 0, 0.8);
  s.support_points_W = {{0.1, 0.15, 0}, {0.1, -0.15, 0}, {-0.1, 0.15, 0}, {-0.1, -0.15, 0}};
  return s;
}

FallSignals Pitched(double angle_rad, double t = 0.0) {
  FallSignals s = Standing(t);
  s.R_WTorso = Eigen::AngleAxisd(angle_rad, V3::UnitY()).toRotationMatrix();
  return s;
}

TEST(DetectorFactory, NamesDefaultsAndUnknown) {
  const std::vector<std::string> expected{"tilt", "com", "capture", "freefall"};
  EXPECT_EQ(DetectorNames(), expected);
  for (const auto& name : DetectorNames()) {
    auto d = MakeDetector(name);
    ASSERT_NE(d, nullptr) << name;
    EXPECT_EQ(d->name(), name);
    EXPECT_DOUBLE_EQ(d->threshold(), *DefaultDetectorThreshold(name));
    EXPECT_FALSE(d->detected());
    EXPECT_TRUE(std::isnan(d->detection_time()));
    EXPECT_TRUE(d->reason().empty());
  }
  EXPECT_EQ(MakeDetector("zmp"), nullptr);
  EXPECT_FALSE(DefaultDetectorThreshold("zmp").has_value());
  EXPECT_NEAR(*DefaultDetectorThreshold("tilt"), 15 * kDeg, 1e-15);  // §2.5
  EXPECT_DOUBLE_EQ(*DefaultDetectorThreshold("com"), 0.05);
  EXPECT_DOUBLE_EQ(*DefaultDetectorThreshold("capture"), 0.02);
  EXPECT_DOUBLE_EQ(*DefaultDetectorThreshold("freefall"), 0.3);
  EXPECT_DOUBLE_EQ(MakeDetector("tilt", 0.5)->threshold(), 0.5);
}

TEST(TiltDetector, FiresAbove15DegreesAndLatches) {
  auto d = MakeDetector("tilt");
  EXPECT_FALSE(d->Update(Standing(0.0)));
  EXPECT_NEAR(d->last_value(), 0.0, 1e-12);
  EXPECT_FALSE(d->Update(Pitched(14.9 * kDeg, 0.1)));
  EXPECT_NEAR(d->last_value(), 14.9 * kDeg, 1e-9);
  EXPECT_TRUE(d->Update(Pitched(-15.1 * kDeg, 0.2)));  // backwards too
  EXPECT_DOUBLE_EQ(d->detection_time(), 0.2);
  EXPECT_NE(d->reason().find("tilt 15.1"), std::string::npos) << d->reason();
  // Latched: upright again still detected, time unchanged.
  EXPECT_TRUE(d->Update(Standing(0.3)));
  EXPECT_DOUBLE_EQ(d->detection_time(), 0.2);
  d->Reset();
  EXPECT_FALSE(d->detected());
  EXPECT_FALSE(d->Update(Standing(0.4)));
}

TEST(TiltDetector, WorksWithoutSupportAndAgainstGravityNotWorldZ) {
  auto d = MakeDetector("tilt");
  FallSignals s = Pitched(20 * kDeg);
  s.support_points_W.clear();
  EXPECT_TRUE(d->Update(s));
  // Gravity tilted by the same 20° as the torso: the torso is aligned with −g.
  auto d2 = MakeDetector("tilt");
  FallSignals s2 = Pitched(20 * kDeg);
  s2.gravity_W = s2.R_WTorso * V3(0, 0, -9.81);
  EXPECT_FALSE(d2->Update(s2));
  EXPECT_NEAR(d2->last_value(), 0.0, 1e-7);
  // A different up axis in the torso frame (IMU mounted with x up).
  auto d3 = MakeDetector("tilt");
  FallSignals s3 = Standing();
  s3.up_Torso = V3::UnitX();
  EXPECT_TRUE(d3->Update(s3));
  EXPECT_NEAR(d3->last_value(), kPi / 2, 1e-12);
}

TEST(ComDetector, FiresWhenProjectionLeavesPolygonByMargin) {
  auto d = MakeDetector("com");
  FallSignals s = Standing(0.0);
  EXPECT_FALSE(d->Update(s));
  EXPECT_NEAR(d->last_value(), -0.1, 1e-12);
  s.t = 0.1;
  s.p_WCom = V3(0.14, 0, 0.75);  // 0.04 m outside < 0.05 m margin
  EXPECT_FALSE(d->Update(s));
  EXPECT_NEAR(d->last_value(), 0.04, 1e-12);
  s.t = 0.2;
  s.p_WCom = V3(0.16, 0, 0.7);
  EXPECT_TRUE(d->Update(s));
  EXPECT_DOUBLE_EQ(d->detection_time(), 0.2);
  EXPECT_NE(d->reason().find("CoM projection 0.060 m"), std::string::npos) << d->reason();
}

TEST(ComDetector, SinglePointAndNoSupport) {
  auto d = MakeDetector("com");
  FallSignals s = Standing();
  s.p_WCom = V3(1, 1, 0.8);
  s.support_points_W.clear();  // in the air: does not fire by itself
  EXPECT_FALSE(d->Update(s));
  EXPECT_TRUE(std::isnan(d->last_value()));
  s.support_points_W = {V3(0, 0, 0)};  // one point: distance to it
  s.p_WCom = V3(0.03, 0.04, 0.8);
  EXPECT_FALSE(d->Update(s));
  EXPECT_NEAR(d->last_value(), 0.05, 1e-12);
  s.p_WCom = V3(0.06, 0, 0.8);
  EXPECT_TRUE(d->Update(s));
}

TEST(CaptureDetector, CapturePointFormula) {
  FallSignals s = Standing();
  s.p_WCom = V3(0.01, 0.02, 0.9);
  s.v_WCom = V3(0.3, -0.1, 0.5);  // vertical velocity ignored
  s.support_plane_point_W = V3(0, 0, 0.1);
  const HorizontalFrame f = HorizontalFrame::FromGravity(s.gravity_W);
  EXPECT_NEAR(CaptureDetector::ComHeight(s, f), 0.8, 1e-12);
  const double omega = std::sqrt(9.81 / 0.8);
  const auto xi = CaptureDetector::CapturePoint(s, f);
  ASSERT_TRUE(xi.has_value());
  EXPECT_NEAR(xi->x(), 0.01 + 0.3 / omega, 1e-12);
  EXPECT_NEAR(xi->y(), 0.02 - 0.1 / omega, 1e-12);
  s.p_WCom.z() = 0.1;  // CoM on the support plane: undefined
  EXPECT_FALSE(CaptureDetector::CapturePoint(s, f).has_value());
}

TEST(CaptureDetector, HeightAlongGravityAboveASlope) {
  // A 30° slope through the origin, rising along +x: under the CoM at x = 0.2 the plane is
  // at z = 0.2·tan 30°.
  FallSignals s = Standing();
  s.p_WCom = V3(0.2, 0, 1.0);
  s.support_plane_normal_W = V3(-std::sin(30 * kDeg), 0, std::cos(30 * kDeg));
  const HorizontalFrame f = HorizontalFrame::FromGravity(s.gravity_W);
  EXPECT_NEAR(CaptureDetector::ComHeight(s, f), 1.0 - 0.2 * std::tan(30 * kDeg), 1e-12);
  s.support_plane_normal_W = V3::UnitX();  // vertical plane: undefined
  EXPECT_TRUE(std::isnan(CaptureDetector::ComHeight(s, f)));
  EXPECT_FALSE(CaptureDetector::CapturePoint(s, f).has_value());
}

TEST(CaptureDetector, AnticipatesComAndTilt) {
  // A rigid inverted pendulum pivoting about the front edge (x = 0.1) of the feet, starting
  // 5° behind the edge with just enough forward angular velocity to go over it: the capture
  // point leaves the polygon before the CoM does and before the tilt reaches 15°.
  auto capture = MakeDetector("capture");
  auto com = MakeDetector("com");
  auto tilt = MakeDetector("tilt");
  const double l = 0.8, g = 9.81, dt = 0.005;
  double th = -5 * kDeg, thd = 0.35;  // rad, rad/s (forward pitch)
  for (int k = 0; k < 1000 && !tilt->detected(); ++k) {
    FallSignals s = Standing(k * dt);
    s.p_WCom = V3(0.1 + l * std::sin(th), 0, l * std::cos(th));
    s.v_WCom = V3(l * std::cos(th) * thd, 0, -l * std::sin(th) * thd);
    s.R_WTorso = Eigen::AngleAxisd(th, V3::UnitY()).toRotationMatrix();
    if (k == 0) {
      capture->Update(s);
      EXPECT_FALSE(capture->detected()) << capture->last_value();
    }
    capture->Update(s);
    com->Update(s);
    tilt->Update(s);
    thd += g / l * std::sin(th) * dt;
    th += thd * dt;
  }
  ASSERT_TRUE(capture->detected());
  ASSERT_TRUE(com->detected());
  ASSERT_TRUE(tilt->detected());
  EXPECT_GT(capture->detection_time(), 0.0);
  EXPECT_LT(capture->detection_time(), com->detection_time());
  EXPECT_LT(capture->detection_time(), tilt->detection_time());
}

TEST(CaptureDetector, NoSupportDoesNotFire) {
  auto d = MakeDetector("capture");
  FallSignals s = Standing();
  s.v_WCom = V3(5, 0, 0);
  s.support_points_W.clear();
  EXPECT_FALSE(d->Update(s));
  s.support_points_W = Standing().support_points_W;
  EXPECT_TRUE(d->Update(s));
}

TEST(FreefallDetector, NeedsConsecutiveTicks) {
  auto d = MakeDetector("freefall");
  FallSignals s = Standing();
  EXPECT_FALSE(d->Update(s));
  EXPECT_NEAR(d->last_value(), 1.0, 1e-12);
  s.specific_force_Imu = V3(0, 0, 0.1 * 9.81);
  s.t = 0.005;
  EXPECT_FALSE(d->Update(s));
  s.t = 0.010;
  EXPECT_FALSE(d->Update(s));
  s.specific_force_Imu = V3(0, 0, 9.81);  // one normal reading resets the count
  s.t = 0.015;
  EXPECT_FALSE(d->Update(s));
  s.specific_force_Imu = V3(0.5, 0.5, 0.5);  // ~0.088 g
  for (int k = 0; k < 2; ++k) {
    s.t += 0.005;
    EXPECT_FALSE(d->Update(s));
  }
  s.t += 0.005;
  EXPECT_TRUE(d->Update(s));  // third consecutive tick
  EXPECT_DOUBLE_EQ(d->detection_time(), s.t);
  EXPECT_NE(d->reason().find("for 3 ticks"), std::string::npos) << d->reason();
}

TEST(FreefallDetector, DropWithOrWithoutSupportAndCustomTicks) {
  FreefallDetector d(0.3, 1);
  FallSignals s = Standing();
  s.specific_force_Imu = V3::Zero();  // feet still touching: fires anyway (documented)
  EXPECT_TRUE(d.Update(s));
  FreefallDetector d0(0.3, 0);  // clamped to 1 tick
  EXPECT_EQ(d0.ticks(), 1);
  d.Reset();
  EXPECT_FALSE(d.detected());
  s.specific_force_Imu = V3(0, 0, 0.31 * 9.81);
  EXPECT_FALSE(d.Update(s));
}

}  // namespace
}  // namespace ukemi::detection
