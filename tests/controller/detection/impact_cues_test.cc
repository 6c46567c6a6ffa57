// §3.5.1's impact cues: force sensors, IMU, encoders (controller/detection/impact_cues.h).
#include "controller/detection/impact_cues.h"

#include <gtest/gtest.h>

#include <limits>

namespace ukemi::detection {
namespace {

const Eigen::Vector3d kStanding(0, 0, 9.81);

TEST(ImpactCues, TheFirstTickHasOnlyTheForceCue) {
  ImpactCues cues;
  // Whatever the IMU and the encoders read, there is nothing to compare them with yet.
  EXPECT_EQ(cues.Update(0, Eigen::Vector3d(0, 0, 500), Eigen::VectorXd::Constant(3, 50)),
            ImpactCue::kNone);
  ImpactCues fresh;
  double size = 0;
  EXPECT_EQ(fresh.Update(1.5, kStanding, Eigen::VectorXd::Zero(3), &size), ImpactCue::kContact);
  EXPECT_EQ(size, 1.5);
}

TEST(ImpactCues, EachCueFiresAboveItsThresholdOnly) {
  ImpactCues cues;  // 1 N, 100 m/s², 5 rad/s per period.
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(2);
  double size = -1;
  EXPECT_EQ(cues.Update(0, kStanding, still), ImpactCue::kNone);
  EXPECT_EQ(cues.Update(1.0, kStanding, still, &size), ImpactCue::kNone) << "1 N is not > 1 N";
  EXPECT_EQ(size, 0);
  // A 99 m/s² change is not an impact; the next tick's change, from there, is.
  EXPECT_EQ(cues.Update(0, kStanding + Eigen::Vector3d(99, 0, 0), still), ImpactCue::kNone);
  EXPECT_EQ(cues.Update(0, kStanding + Eigen::Vector3d(99, 0, 101), still, &size), ImpactCue::kImu);
  EXPECT_NEAR(size, 101, 1e-12);
  EXPECT_EQ(
      cues.Update(0, kStanding + Eigen::Vector3d(99, 0, 101), Eigen::Vector2d(0, -5.5), &size),
      ImpactCue::kJointVelocity);
  EXPECT_NEAR(size, 5.5, 1e-12);
  // The force sensors come first when several fire.
  EXPECT_EQ(cues.Update(40, Eigen::Vector3d(0, 0, 900), Eigen::Vector2d(30, 0), &size),
            ImpactCue::kContact);
  EXPECT_EQ(size, 40);
  // An IMU jump and a joint jump together: the IMU is named.
  EXPECT_EQ(cues.Update(0, kStanding, Eigen::Vector2d(0, 0)), ImpactCue::kImu);
}

TEST(ImpactCues, AnInfiniteThresholdTurnsACueOff) {
  ImpactCueSettings s;
  s.joint_velocity_jump = std::numeric_limits<double>::infinity();
  s.imu_jump = std::numeric_limits<double>::infinity();
  ImpactCues cues(s);
  EXPECT_EQ(cues.Update(0, kStanding, Eigen::VectorXd::Zero(1)), ImpactCue::kNone);
  EXPECT_EQ(cues.Update(0, Eigen::Vector3d(0, 0, 1e4), Eigen::VectorXd::Constant(1, 1e4)),
            ImpactCue::kNone);
  EXPECT_EQ(cues.Update(2, kStanding, Eigen::VectorXd::Zero(1)), ImpactCue::kContact);
  EXPECT_STREQ(ToString(ImpactCue::kJointVelocity), "joint velocity");
}

}  // namespace
}  // namespace ukemi::detection
