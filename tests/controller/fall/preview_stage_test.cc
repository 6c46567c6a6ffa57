// The preview stage on hrp4like's kinematics (no Simbody): its series, the contacts it plans
// from, and what it gives before and after a plan.
#include "controller/fall/preview_stage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controller/fall/compliance_stage.h"
#include "controller/fall/environment.h"
#include "controller/fall/impact_stage.h"
#include "tests/common/kinematic_hrp4like.h"

namespace ukemi::fall {
namespace {

class PreviewStageTest : public ::testing::Test {
 protected:
  PreviewStageTest()
      : model_(test::StandingHrp4like()),
        robot_(test::Hrp4likeFallRobot(*model_)),
        ground_(PlanarSurfaces({SurfaceSpec{}})),
        impact_(ImpactConfig{}, robot_, ground_, *model_, Eigen::Vector3d(0, 0, -9.81)),
        compliance_(ComplianceConfig{}, robot_, *model_, "goldfarb_idnani", 0.005) {}

  PreviewStage Stage(ControllerLog& log, PreviewConfig config = {}) const {
    config.threads = 1;
    return PreviewStage(config, robot_, "goldfarb_idnani", "", 0.6, Eigen::Vector3d(0, 0, -9.81),
                        log);
  }
  /// Standing on both soles (two contacts each, normals tilted toward +x and −y on the left).
  SensorReadings OnTheFeet() const {
    SensorReadings s = test::Readings(*model_, 1.0);
    s.contact_bodies = &bodies_;
    for (int b = 0; b < 2; ++b)
      for (double dx : {-0.05, 0.08}) {
        ContactSample c;
        c.contact_body = b;
        c.point_W = model_->PointPosition(b == 0 ? "L_sole" : "R_sole", Eigen::Vector3d(dx, 0, 0));
        c.normal_W = b == 0 ? Eigen::Vector3d(0.1, -0.1, 1) : Eigen::Vector3d::UnitZ();
        c.normal_force = 150;
        s.contacts.push_back(c);
      }
    return s;
  }

  std::unique_ptr<test::KinematicRobotModel> model_;
  FallRobot robot_;
  std::vector<PlanarSurface> ground_;
  ImpactStage impact_;
  ComplianceStage compliance_;
  const std::vector<std::string> bodies_ = {"L_foot", "R_foot"};
};

TEST_F(PreviewStageTest, AddsItsSeriesAndLogsNothingBeforeAPlanAttempt) {
  ControllerLog log;
  log.series_names = {"first"};
  PreviewStage stage = Stage(log);
  // The momentum and gravity totals and per limb (3 axes each), the time and the status.
  ASSERT_EQ(log.series_names.size(), 1u + 6 + 4 * 6 + 2);
  EXPECT_EQ(log.series_names[1], "momentum_x");
  EXPECT_EQ(log.series_names[7], "momentum_left_hand_x");
  EXPECT_EQ(log.series_names.back(), "preview_ok");
  EXPECT_FALSE(stage.has_plan());
  EXPECT_EQ(stage.Track(1.0), nullptr);
  EXPECT_TRUE(stage.Joints(compliance_.limb_joints()).empty());
  std::vector<double> values;
  stage.Log(true, OnTheFeet(), values);
  ASSERT_EQ(values.size(), log.series_names.size() - 1);
  for (double v : values) EXPECT_TRUE(std::isnan(v));
}

TEST_F(PreviewStageTest, TheContactsAreTheLimbsTouchingWithTheirJointsAndMeanNormals) {
  ControllerLog log;
  const PreviewStage stage = Stage(log);
  const SensorReadings s = OnTheFeet();
  const std::vector<preview::PreviewContact> contacts =
      stage.Contacts(s, *model_, impact_, compliance_.limb_joints());
  ASSERT_EQ(contacts.size(), 2u);  // The hands touch nothing.
  EXPECT_EQ(contacts[0].name, "lf");
  EXPECT_EQ(contacts[1].name, "rf");
  EXPECT_EQ(contacts[0].frame, robot_.limb("left_foot").frame);
  EXPECT_EQ(contacts[0].joints, compliance_.limb_joints().at("left_foot"));
  EXPECT_NEAR((contacts[0].normal - Eigen::Vector3d(0.1, -0.1, 1).normalized()).norm(), 0, 1e-12);
  EXPECT_EQ(contacts[1].normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(contacts[1].friction, 0.6);
}

TEST_F(PreviewStageTest, APlanGivesTheCoMTaskAndThePlannedFeetsJoints) {
  ControllerLog log;
  PreviewStage stage = Stage(log);
  const SensorReadings s = OnTheFeet();
  stage.Plan(s, *model_, 10, impact_, compliance_.limb_joints(), log);
  EXPECT_EQ(log.qp_solves, 1 + 2);  // The FDQP and one LMPC per contact.
  ASSERT_TRUE(stage.has_plan()) << (log.events.empty() ? "" : log.events.back().what);
  ASSERT_EQ(log.events.size(), 1u);
  EXPECT_EQ(log.events[0].what.rfind("preview: 2 contacts", 0), 0u) << log.events[0].what;
  const tasks::Task* com = stage.Track(1.0);
  ASSERT_NE(com, nullptr);
  EXPECT_EQ(com->weight, 100);
  EXPECT_EQ(com->stiffness, 50);
  std::vector<int> want = compliance_.limb_joints().at("left_foot");
  const std::vector<int>& right = compliance_.limb_joints().at("right_foot");
  want.insert(want.end(), right.begin(), right.end());
  EXPECT_EQ(stage.Joints(compliance_.limb_joints()), want);
  // Within replan_ticks of it, no new plan.
  stage.Plan(s, *model_, 10, impact_, compliance_.limb_joints(), log);
  EXPECT_EQ(log.qp_solves, 3);
  std::vector<double> values;
  stage.Log(true, s, values);
  EXPECT_FALSE(std::isnan(values.back()));
  EXPECT_EQ(values.back(), 1.0);  // preview_ok.
}

}  // namespace
}  // namespace ukemi::fall
