#include "controller/detection/fall_direction.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace ukemi::detection {
namespace {

using V3 = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

FallSignals At(double t, const V3& com, const V3& vcom = V3::Zero()) {
  FallSignals s;
  s.t = t;
  s.p_WCom = com;
  s.v_WCom = vcom;
  return s;
}

TEST(FallDirection, Eq22ComDisplacementSinceDetection) {
  FallDirectionEstimator est;
  est.Start(At(1.0, V3(0.2, 0.1, 0.8)));
  EXPECT_TRUE(est.started());
  // The CoM moved by (0.03, 0.04) horizontally and dropped: d^f = (0.6, 0.8, 0).
  const FallDirection& d = est.Update(At(1.1, V3(0.23, 0.14, 0.7), V3(-1, 0, 0)));
  EXPECT_EQ(d.source, FallDirectionSource::kComDisplacement);
  EXPECT_TRUE(d.d_f_W.isApprox(V3(0.6, 0.8, 0), 1e-12));
  EXPECT_NEAR(d.com_displacement, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(d.t, 1.1);
  EXPECT_EQ(ToString(d.source), "com-displacement");
}

TEST(FallDirection, ProjectedOnGravityOrthogonalPlane) {
  FallDirectionEstimator est;
  FallSignals s0 = At(0, V3(0, 0, 1));
  s0.gravity_W = V3(-9.81, 0, 0);  // "up" is +x
  est.Start(s0);
  FallSignals s1 = At(0.1, V3(0.5, 0, 1.01));  // moving along up: ignored
  s1.gravity_W = s0.gravity_W;
  const FallDirection& d = est.Update(s1);
  EXPECT_EQ(d.source, FallDirectionSource::kComDisplacement);
  EXPECT_TRUE(d.d_f_W.isApprox(V3(0, 0, 1), 1e-9));
  EXPECT_NEAR(d.d_f_W.x(), 0.0, 1e-12);
}

TEST(FallDirection, FallbacksVelocityThenTiltThenPrevious) {
  FallDirectionEstimator est;
  est.Start(At(0, V3(0, 0, 0.8)));
  // Not moved yet (< 1 mm) but moving to −y: velocity direction.
  FallDirection d = est.Update(At(0.005, V3(0, -0.0005, 0.8), V3(0, -0.2, 0.1)));
  EXPECT_EQ(d.source, FallDirectionSource::kComVelocity);
  EXPECT_TRUE(d.d_f_W.isApprox(V3(0, -1, 0), 1e-12));
  // Still, but the torso rolled to its right (−y): tilt direction.
  FallSignals s = At(0.01, V3(0, 0, 0.8));
  s.R_WTorso = Eigen::AngleAxisd(10 * kDeg, V3::UnitX()).toRotationMatrix();  // z → −y
  d = est.Update(s);
  EXPECT_EQ(d.source, FallDirectionSource::kTorsoTilt);
  EXPECT_TRUE(d.d_f_W.isApprox(V3(0, -1, 0), 1e-12));
  EXPECT_EQ(d.fall_class, FallClass::kSideRight);
  // Nothing usable: keep the last valid direction.
  d = est.Update(At(0.015, V3(0, 0, 0.8)));
  EXPECT_EQ(d.source, FallDirectionSource::kPrevious);
  EXPECT_TRUE(d.d_f_W.isApprox(V3(0, -1, 0), 1e-12));
}

TEST(FallDirection, NothingUsableAtAll) {
  FallDirectionEstimator est;
  const FallDirection& d = est.Update(At(0, V3(0, 0, 0.8)));  // starts implicitly
  EXPECT_TRUE(est.started());
  EXPECT_EQ(d.source, FallDirectionSource::kNone);
  EXPECT_TRUE(d.d_f_W.isZero());
  EXPECT_TRUE(std::isnan(d.theta));
  EXPECT_EQ(d.fall_class, FallClass::kUnknown);
  est.Reset();
  EXPECT_FALSE(est.started());
}

// The torso faces `yaw` (about z); the CoM moves by 5 cm towards world angle `dir`.
FallDirection FallTowards(double yaw, double dir) {
  FallDirectionEstimator est;
  FallSignals s0 = At(0, V3(0, 0, 0.8));
  s0.R_WTorso = Eigen::AngleAxisd(yaw, V3::UnitZ()).toRotationMatrix();
  est.Start(s0);
  FallSignals s1 = s0;
  s1.t = 0.1;
  s1.p_WCom = V3(0.05 * std::cos(dir), 0.05 * std::sin(dir), 0.75);
  return est.Update(s1);
}

TEST(FallDirection, ClassesRelativeToTorso) {
  const double yaw = 30 * kDeg;
  FallDirection d = FallTowards(yaw, yaw + 10 * kDeg);
  EXPECT_EQ(d.fall_class, FallClass::kFront);
  EXPECT_NEAR(d.theta, 10 * kDeg, 1e-9);
  EXPECT_TRUE(d.d_t_W.isApprox(V3(std::cos(yaw), std::sin(yaw), 0), 1e-12));
  d = FallTowards(yaw, yaw + 180 * kDeg - 20 * kDeg);
  EXPECT_EQ(d.fall_class, FallClass::kBack);
  EXPECT_NEAR(d.theta, 160 * kDeg, 1e-9);
  d = FallTowards(yaw, yaw + 90 * kDeg);
  EXPECT_EQ(d.fall_class, FallClass::kSideLeft);
  EXPECT_NEAR(d.theta, 90 * kDeg, 1e-9);
  d = FallTowards(yaw, yaw - 70 * kDeg);
  EXPECT_EQ(d.fall_class, FallClass::kSideRight);
  EXPECT_NEAR(d.theta, -70 * kDeg, 1e-9);
  EXPECT_EQ(ToString(FallClass::kSideRight), "side-right");
}

TEST(FallDirection, ClassifyBoundaries) {
  const double h = 45 * kDeg;
  EXPECT_EQ(FallDirectionEstimator::Classify(0.0, h), FallClass::kFront);
  EXPECT_EQ(FallDirectionEstimator::Classify(-44 * kDeg, h), FallClass::kFront);
  EXPECT_EQ(FallDirectionEstimator::Classify(46 * kDeg, h), FallClass::kSideLeft);
  EXPECT_EQ(FallDirectionEstimator::Classify(-134 * kDeg, h), FallClass::kSideRight);
  EXPECT_EQ(FallDirectionEstimator::Classify(kPi, h), FallClass::kBack);
  EXPECT_EQ(FallDirectionEstimator::Classify(-136 * kDeg, h), FallClass::kBack);
  EXPECT_EQ(FallDirectionEstimator::Classify(std::nan(""), h), FallClass::kUnknown);
}

TEST(FallDirection, TorsoHeadingWhenPitchedNinetyDegrees) {
  const HorizontalFrame f = HorizontalFrame::FromGravity(V3(0, 0, -9.81));
  FallSignals s;
  // Face down (forward axis points down): heading is still +x.
  s.R_WTorso = Eigen::AngleAxisd(90 * kDeg, V3::UnitY()).toRotationMatrix();
  EXPECT_TRUE(FallDirectionEstimator::TorsoHeading(s, f).isApprox(V3::UnitX(), 1e-9));
  // On the back (forward axis points up): heading still +x.
  s.R_WTorso = Eigen::AngleAxisd(-90 * kDeg, V3::UnitY()).toRotationMatrix();
  EXPECT_TRUE(FallDirectionEstimator::TorsoHeading(s, f).isApprox(V3::UnitX(), 1e-9));
  // Pitched 40° forward: the projected forward axis.
  s.R_WTorso = Eigen::AngleAxisd(40 * kDeg, V3::UnitY()).toRotationMatrix();
  EXPECT_TRUE(FallDirectionEstimator::TorsoHeading(s, f).isApprox(V3::UnitX(), 1e-9));
}

}  // namespace
}  // namespace ukemi::detection
