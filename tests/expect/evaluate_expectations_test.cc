// Each expectation kind, passing and failing, with the value it reports as measured.
#include "expect/evaluate_expectations.h"

#include <gtest/gtest.h>

#include "tests/common/recording_fixtures.h"

namespace ukemi {
namespace {

using testing::MakeRecording;
using testing::MakeScenario;

ExpectationResult EvaluateOne(const Scenario& s, const Recording& r,
                              const RobotDescription* robot = nullptr) {
  const std::vector<ExpectationResult> results = EvaluateExpectations(s, r, robot);
  EXPECT_EQ(results.size(), 1u);
  return results.at(0);
}

TEST(EvaluateExpectationsTest, CarriesTextFileAndLine) {
  const Scenario s = MakeScenario(ExpectationKind::kNoJointLimitHit, 0, 0, "", {}, 12,
                                  "no joint limit hit");
  const ExpectationResult r = EvaluateOne(s, MakeRecording());
  EXPECT_EQ(r.text, "no joint limit hit");
  EXPECT_EQ(r.file, "scenes/test.fall");
  EXPECT_EQ(r.line, 12);
}

TEST(EvaluateExpectationsTest, NoJointLimitHit) {
  const Scenario s = MakeScenario(ExpectationKind::kNoJointLimitHit);
  Recording rec = MakeRecording();
  ExpectationResult r = EvaluateOne(s, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(*r.measured, 0);
  rec.stop_hits = {{"R_KNEE_P", 0.45, 0.01, true}, {"R_KNEE_P", 0.5, 0.01, true}};
  r = EvaluateOne(s, rec);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(*r.measured, 1);
  EXPECT_NE(r.detail.find("R_KNEE_P"), std::string::npos);
}

TEST(EvaluateExpectationsTest, ImuPeakBelow) {
  Recording rec = MakeRecording();
  rec.imu_specific_force[10] = Eigen::Vector3d(0, 0, 50);
  ExpectationResult r = EvaluateOne(MakeScenario(ExpectationKind::kImuPeakBelow, 78.45), rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 50);
  EXPECT_DOUBLE_EQ(*r.limit, 78.45);
  EXPECT_EQ(r.unit, "m/s^2");
  r = EvaluateOne(MakeScenario(ExpectationKind::kImuPeakBelow, 50.0), rec);
  EXPECT_FALSE(r.passed);  // strictly below
}

TEST(EvaluateExpectationsTest, TorquesWithinLimitsToleratesSaturationExactlyAtTheLimit) {
  const Scenario s = MakeScenario(ExpectationKind::kTorquesWithinLimits);
  Recording rec = MakeRecording();
  rec.tau[0] = 100.0 * (1 + 1e-12);
  ExpectationResult r = EvaluateOne(s, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.limit, 1.0);
  EXPECT_NEAR(*r.measured, 1.0, 1e-9);
  rec.tau[0] = -100.001;
  r = EvaluateOne(s, rec);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(*r.measured, 1.00001, 1e-12);
}

TEST(EvaluateExpectationsTest, FallDetectedWithinAndNoFallDetected) {
  Recording rec = MakeRecording();
  const Scenario within = MakeScenario(ExpectationKind::kFallDetectedWithin, 0.6, 0, "s");
  const Scenario none = MakeScenario(ExpectationKind::kNoFallDetected);
  EXPECT_FALSE(EvaluateOne(within, rec).passed);
  EXPECT_FALSE(EvaluateOne(within, rec).measured);
  EXPECT_TRUE(EvaluateOne(none, rec).passed);
  for (size_t s = 550; s < rec.num_samples(); ++s) rec.phase[s] = "falling";
  ExpectationResult r = EvaluateOne(within, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.55);
  EXPECT_FALSE(EvaluateOne(none, rec).passed);
  EXPECT_FALSE(EvaluateOne(MakeScenario(ExpectationKind::kFallDetectedWithin, 0.5), rec).passed);
}

TEST(EvaluateExpectationsTest, FirstContactOnPassesForASubsetOfTheNamedBodies) {
  Recording rec = MakeRecording();
  const Scenario feet = MakeScenario(ExpectationKind::kFirstContactOn, 0, 0, "",
                                     {"R_ANKLE_R_LINK", "L_ANKLE_R_LINK"});
  EXPECT_FALSE(EvaluateOne(feet, rec).passed);  // no impact at all
  rec.first_contacts = {{"R_ANKLE_R_LINK", "ground", 0.452, false},
                        {"BODY", "ground", 0.9, false}};
  ExpectationResult r = EvaluateOne(feet, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.452);
  rec.first_contacts.push_back({"BODY", "ground", 0.4525, false});
  r = EvaluateOne(feet, rec);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.detail.find("BODY"), std::string::npos);
}

TEST(EvaluateExpectationsTest, FirstContactOnMapsMergedLinksToTheirBody) {
  RobotDescription robot;
  BodyDescription body;
  body.name = "R_ANKLE_R_LINK";
  body.merged_links = {"r_sole"};
  robot.bodies.push_back(body);
  NamedFrame sole{"r_sole", 0, Pose{}};
  robot.frames.push_back(sole);
  Recording rec = MakeRecording();
  rec.first_contacts = {{"R_ANKLE_R_LINK", "ground", 0.452, false}};
  const Scenario s = MakeScenario(ExpectationKind::kFirstContactOn, 0, 0, "", {"r_sole"});
  EXPECT_FALSE(EvaluateOne(s, rec).passed);  // without the robot the names are compared as is
  EXPECT_TRUE(EvaluateOne(s, rec, &robot).passed);
}

TEST(EvaluateExpectationsTest, AtRestBy) {
  Recording rec = MakeRecording();
  for (size_t s = 0; s < rec.num_samples(); ++s)
    rec.com_velocity[s] = Eigen::Vector3d(0, 0, std::max(0.0, 1.0 - rec.t[s]));
  ExpectationResult r = EvaluateOne(MakeScenario(ExpectationKind::kAtRestBy, 1.0, 0, "s"), rec);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(*r.measured, 0.991, 1e-12);
  EXPECT_FALSE(EvaluateOne(MakeScenario(ExpectationKind::kAtRestBy, 0.9, 0, "s"), rec).passed);
  rec.com_velocity.back() = Eigen::Vector3d(1, 0, 0);
  r = EvaluateOne(MakeScenario(ExpectationKind::kAtRestBy, 1.0, 0, "s"), rec);
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.measured);
}

TEST(EvaluateExpectationsTest, AtRestAfterImpactCountsFromTheFirstImpact) {
  Recording rec = MakeRecording();
  for (size_t s = 0; s < rec.num_samples(); ++s)
    rec.com_velocity[s] = Eigen::Vector3d(0, 0, std::max(0.0, 1.0 - rec.t[s]));
  const Scenario within = MakeScenario(ExpectationKind::kAtRestAfterImpact, 0.6, 0, "s");
  ExpectationResult r = EvaluateOne(within, rec);
  EXPECT_FALSE(r.passed);  // no impact: nothing to come to rest from
  EXPECT_FALSE(r.measured);
  EXPECT_NE(r.detail.find("no impact"), std::string::npos);
  rec.first_contacts = {{"R_ANKLE_R_LINK", "ground", 0.452, false}};
  r = EvaluateOne(within, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(*r.measured, 0.991 - 0.452, 1e-9);
  EXPECT_DOUBLE_EQ(*r.limit, 0.6);
  EXPECT_EQ(r.unit, "s");
  EXPECT_FALSE(
      EvaluateOne(MakeScenario(ExpectationKind::kAtRestAfterImpact, 0.5, 0, "s"), rec).passed);
  rec.com_velocity.back() = Eigen::Vector3d(1, 0, 0);  // moving at the end: never at rest
  r = EvaluateOne(within, rec);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.detail.find("never at rest"), std::string::npos);
}

TEST(EvaluateExpectationsTest, AtRestAfterLastImpactCountsFromTheLastImpact) {
  Recording rec = MakeRecording();
  for (size_t s = 0; s < rec.num_samples(); ++s)
    rec.com_velocity[s] = Eigen::Vector3d(0, 0, std::max(0.0, 1.0 - rec.t[s]));  // rest 0.991 s
  const Scenario within = MakeScenario(ExpectationKind::kAtRestAfterLastImpact, 0.4, 0, "s");
  ExpectationResult r = EvaluateOne(within, rec);
  EXPECT_FALSE(r.passed);  // no impact
  EXPECT_FALSE(r.measured);
  EXPECT_NE(r.detail.find("no impact"), std::string::npos);
  // First impact at 0.452 s; R_hand lands at 0.452 s, leaves at 0.5 s, lands again at 0.7 s.
  rec.contact_bodies.push_back("R_hand");
  ContactSample hand;
  hand.contact_body = 2;
  rec.contacts_begin.assign(1, 0);
  for (size_t s = 0; s < rec.num_samples(); ++s) {
    if ((s >= 452 && s < 500) || s >= 700) rec.contacts.push_back(hand);
    rec.contacts_begin.push_back(rec.contacts.size());
  }
  rec.first_contacts = {{"R_hand", "ground", 0.452, false}};
  r = EvaluateOne(within, rec);
  EXPECT_TRUE(r.passed) << r.detail;
  EXPECT_NEAR(*r.measured, 0.991 - 0.7, 1e-9);
  EXPECT_EQ(r.unit, "s");
  EXPECT_NEAR(*r.time_s, 0.991, 1e-9);
  EXPECT_NE(r.detail.find("after the last impact (at 0.7 s)"), std::string::npos) << r.detail;
  // The same run fails `at rest within 0.4 s of impact` (0.539 s after the first).
  EXPECT_FALSE(
      EvaluateOne(MakeScenario(ExpectationKind::kAtRestAfterImpact, 0.4, 0, "s"), rec).passed);
  EXPECT_FALSE(
      EvaluateOne(MakeScenario(ExpectationKind::kAtRestAfterLastImpact, 0.25, 0, "s"), rec).passed);
  // At rest before the last impact: at rest at it, 0 s.
  for (size_t s = 0; s < rec.num_samples(); ++s)
    rec.com_velocity[s] = Eigen::Vector3d(0, 0, std::max(0.0, 0.6 - rec.t[s]));
  r = EvaluateOne(within, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.0);
  rec.com_velocity.back() = Eigen::Vector3d(1, 0, 0);  // moving at the end: never at rest
  r = EvaluateOne(within, rec);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.detail.find("never at rest after the last impact at 0.7 s"), std::string::npos)
      << r.detail;
}

TEST(EvaluateExpectationsTest, KChatterBelowItsLimitAndZeroWithoutAChange) {
  Recording rec = MakeRecording();  // K constant: no chatter
  const Scenario s = MakeScenario(ExpectationKind::kKChatterBelow, 3);
  ExpectationResult r = EvaluateOne(s, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.0);
  EXPECT_EQ(r.unit, "");
  EXPECT_FALSE(r.time_s);
  rec.first_contacts = {{"BODY", "ground", 0.3, false}};
  r = EvaluateOne(s, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_NE(r.detail.find("no joint's K changed"), std::string::npos) << r.detail;
  // L_KNEE_P's K: 1000 → 0 at 0.5 s → 1000 at 0.6 s → 0 at 0.7 s, a step of 1000 each: 3.
  for (size_t i = 500; i < rec.num_samples(); ++i)
    rec.K[i * 2 + 1] = (i >= 600 && i < 700) ? 1000 : 0;
  r = EvaluateOne(s, rec);
  EXPECT_FALSE(r.passed);  // strictly below
  EXPECT_NEAR(*r.measured, 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(*r.limit, 3.0);
  EXPECT_EQ(r.detail, "K chatter 3 on L_KNEE_P");
  EXPECT_DOUBLE_EQ(*r.time_s, 0.5);  // the first of the largest steps
  EXPECT_TRUE(EvaluateOne(MakeScenario(ExpectationKind::kKChatterBelow, 3.5), rec).passed);
}

TEST(EvaluateExpectationsTest, QpFailuresBelowIsTheShareOfFailedSolves) {
  Recording rec = MakeRecording();
  const Scenario one_percent = MakeScenario(ExpectationKind::kQpFailuresBelow, 0.01);
  ExpectationResult r = EvaluateOne(one_percent, rec);  // No QP ran: 0 %.
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.0);
  EXPECT_NE(r.detail.find("no QP was solved"), std::string::npos);
  rec.controller.qp_solves = 400;
  rec.controller.qp_failures = 3;
  r = EvaluateOne(one_percent, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.0075);
  EXPECT_DOUBLE_EQ(*r.limit, 0.01);
  EXPECT_EQ(r.unit, "");
  EXPECT_EQ(r.detail, "3 of 400 QP solves failed (0.75 %)");
  rec.controller.qp_failures = 4;  // exactly 1 %: not below
  r = EvaluateOne(one_percent, rec);
  EXPECT_FALSE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.01);
  rec.controller.qp_solves = 0;  // failures without a solve (QPs that could not be built)
  r = EvaluateOne(one_percent, rec);
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.measured);
  EXPECT_EQ(r.detail, "4 QP failure(s) and no solve");
}

TEST(EvaluateExpectationsTest, ComRiseBelowAfterTheLastImpact) {
  Recording rec = MakeRecording();  // CoM at 0.7 m throughout
  const Scenario s = MakeScenario(ExpectationKind::kComRiseBelow, 0.03, 0, "m");
  ExpectationResult r = EvaluateOne(s, rec);
  EXPECT_FALSE(r.passed);  // no impact
  EXPECT_FALSE(r.measured);
  EXPECT_NE(r.detail.find("no impact"), std::string::npos);
  rec.first_contacts = {{"BODY", "ground", 0.45, false}};  // the only impact
  r = EvaluateOne(s, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.0);
  EXPECT_DOUBLE_EQ(*r.time_s, 0.45);
  EXPECT_EQ(r.unit, "m");
  rec.com[800].z() = 0.72;  // 2 cm up
  r = EvaluateOne(s, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_NEAR(*r.measured, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(*r.time_s, 0.8);
  rec.com[900].z() = 0.75;  // 5 cm up
  r = EvaluateOne(s, rec);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(*r.measured, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(*r.time_s, 0.9);
  EXPECT_NE(r.detail.find("CoM rose 0.05 m"), std::string::npos) << r.detail;
}

TEST(EvaluateExpectationsTest, NoFallSingularityUsesTheMetricWhenPresent) {
  const Scenario s = MakeScenario(ExpectationKind::kNoFallSingularity);
  const Recording rec = MakeRecording();
  Metrics m = ComputeMetrics(rec);
  EXPECT_FALSE(EvaluateExpectations(s, rec, m)[0].passed);  // not computed → cannot hold
  m.min_singularity_angle_deg = 12.0;
  ExpectationResult r = EvaluateExpectations(s, rec, m)[0];
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.limit, 10.0);
  EXPECT_EQ(r.unit, "deg");
  m.min_singularity_angle_deg = 8.0;
  EXPECT_FALSE(EvaluateExpectations(s, rec, m)[0].passed);
}

TEST(EvaluateExpectationsTest, HandsLandNearBipNeedsEveryAimedHandOnItsSurfaceAndNearItsBip) {
  const Scenario s = MakeScenario(ExpectationKind::kHandsLandNearBip, 0.05, 0, "m");
  const Recording rec = MakeRecording();
  Metrics m = ComputeMetrics(rec);
  EXPECT_FALSE(EvaluateExpectations(s, rec, m)[0].passed);  // No hand was aimed.
  Metrics::Landing left;
  left.body = "L_hand";
  left.surface = "desk/top";
  left.landed_surface = "desk";
  left.distance_m = 0.019;
  Metrics::Landing right = left;
  right.body = "R_hand";
  right.distance_m = 0.023;
  m.landings = {left, right};
  ExpectationResult r = EvaluateExpectations(s, rec, m)[0];
  EXPECT_TRUE(r.passed) << r.detail;
  EXPECT_DOUBLE_EQ(*r.measured, 0.023);  // The worse hand.
  EXPECT_EQ(r.unit, "m");
  m.landings[1].distance_m = 0.06;
  EXPECT_FALSE(EvaluateExpectations(s, rec, m)[0].passed);
  m.landings[1].distance_m = 0.02;
  m.landings[1].landed_surface = "ground";  // Near its BIP, but not on the chosen surface.
  r = EvaluateExpectations(s, rec, m)[0];
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.detail.find("landed on ground"), std::string::npos) << r.detail;
  m.landings[1].landed_surface = "desk";
  m.landings[1].distance_m.reset();  // Never touched anything.
  EXPECT_FALSE(EvaluateExpectations(s, rec, m)[0].passed);
}

TEST(EvaluateExpectationsTest, MaxContactForceBelow) {
  Recording rec = MakeRecording();
  rec.contact_normal_force[400 * 2 + 1] = 900.0;  // L_ANKLE_R_LINK at 0.4 s
  ExpectationResult r = EvaluateOne(
      MakeScenario(ExpectationKind::kMaxContactForceBelow, 1000, 0, "N", {"L_ANKLE_R_LINK"}), rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 900.0);
  EXPECT_EQ(r.unit, "N");
  r = EvaluateOne(
      MakeScenario(ExpectationKind::kMaxContactForceBelow, 500, 0, "N", {"R_ANKLE_R_LINK"}), rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 190.0);
  r = EvaluateOne(MakeScenario(ExpectationKind::kMaxContactForceBelow, 800, 0, "N",
                               {"L_ANKLE_R_LINK"}),
                  rec);
  EXPECT_FALSE(r.passed);
  r = EvaluateOne(
      MakeScenario(ExpectationKind::kMaxContactForceBelow, 800, 0, "N", {"BODY"}), rec);
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.measured);
}

TEST(EvaluateExpectationsTest, ComHeightAboveAtEnd) {
  Recording rec = MakeRecording();
  rec.com.back().z() = 0.2;
  ExpectationResult r =
      EvaluateOne(MakeScenario(ExpectationKind::kComHeightAboveAtEnd, 0.15, 0, "m"), rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.measured, 0.2);
  EXPECT_FALSE(
      EvaluateOne(MakeScenario(ExpectationKind::kComHeightAboveAtEnd, 0.25, 0, "m"), rec).passed);
}

TEST(EvaluateExpectationsTest, FirstImpactWithinAClosedInterval) {
  Recording rec = MakeRecording();
  rec.first_contacts = {{"R_ANKLE_R_LINK", "ground", 0.452, false}};
  const Scenario s = MakeScenario(ExpectationKind::kFirstImpactWithin, 0.40, 0.50, "s");
  ExpectationResult r = EvaluateOne(s, rec);
  EXPECT_TRUE(r.passed);
  EXPECT_DOUBLE_EQ(*r.limit_low, 0.40);
  EXPECT_DOUBLE_EQ(*r.limit, 0.50);
  EXPECT_FALSE(
      EvaluateOne(MakeScenario(ExpectationKind::kFirstImpactWithin, 0.46, 0.5, "s"), rec).passed);
  rec.first_contacts.clear();
  EXPECT_FALSE(EvaluateOne(s, rec).passed);
}

// ExpectationResult::time_s: the sample of the measured extreme, the first event, the end.
TEST(EvaluateExpectationsTest, TimeIsTheMomentOfTheVerdict) {
  Recording rec = MakeRecording();
  rec.imu_specific_force[250] = Eigen::Vector3d(30, 0, 40);  // |f| = 50 at 0.25 s
  rec.tau[2 * 600] = -90.0;                                  // R_KNEE_P at 0.6 s: ratio 0.9
  rec.contact_normal_force[700 * 2 + 1] = 900.0;             // L_ANKLE_R_LINK at 0.7 s
  rec.stop_hits = {{"R_KNEE_P", 0.5, 0.01, true}, {"L_KNEE_P", 0.45, 0.01, true}};
  EXPECT_DOUBLE_EQ(*EvaluateOne(MakeScenario(ExpectationKind::kImuPeakBelow, 10), rec).time_s,
                   0.25);
  EXPECT_DOUBLE_EQ(*EvaluateOne(MakeScenario(ExpectationKind::kTorquesWithinLimits), rec).time_s,
                   0.6);
  EXPECT_DOUBLE_EQ(*EvaluateOne(MakeScenario(ExpectationKind::kMaxContactForceBelow, 500, 0, "N",
                                             {"L_ANKLE_R_LINK"}),
                                rec)
                        .time_s,
                   0.7);
  EXPECT_DOUBLE_EQ(*EvaluateOne(MakeScenario(ExpectationKind::kNoJointLimitHit), rec).time_s, 0.45);
  EXPECT_DOUBLE_EQ(
      *EvaluateOne(MakeScenario(ExpectationKind::kComHeightAboveAtEnd, 1, 0, "m"), rec).time_s,
      1.0);
  // Nothing happened: no time.
  EXPECT_FALSE(EvaluateOne(MakeScenario(ExpectationKind::kFallDetectedWithin, 1), rec).time_s);
  EXPECT_FALSE(
      EvaluateOne(MakeScenario(ExpectationKind::kNoJointLimitHit), MakeRecording()).time_s);
}

TEST(EvaluateExpectationsTest, AllPassed) {
  EXPECT_TRUE(AllPassed({}));
  ExpectationResult ok, bad;
  ok.passed = true;
  EXPECT_TRUE(AllPassed({ok, ok}));
  EXPECT_FALSE(AllPassed({ok, bad}));
}

}  // namespace
}  // namespace ukemi
