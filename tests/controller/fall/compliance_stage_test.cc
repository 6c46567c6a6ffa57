// The compliance stage on hrp4like's kinematics (no Simbody): each limb's own joints, the gain
// strategies' gains before and at an impact, the landed limbs' references, the adaptive QP.
#include "controller/fall/compliance_stage.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "controller/fall/environment.h"
#include "controller/fall/impact_stage.h"
#include "tests/common/kinematic_hrp4like.h"

namespace ukemi::fall {
namespace {

class ComplianceStageTest : public ::testing::Test {
 protected:
  ComplianceStageTest()
      : model_(test::StandingHrp4like()),
        robot_(test::Hrp4likeFallRobot(*model_)),
        ground_(PlanarSurfaces({SurfaceSpec{}})),
        impact_(ImpactConfig{}, robot_, ground_, *model_, Eigen::Vector3d(0, 0, -9.81)) {}

  ComplianceStage Stage(GainStrategy g) const {
    ComplianceConfig c;
    c.gains = g;
    return ComplianceStage(c, robot_, *model_, "goldfarb_idnani", 0.005);
  }
  std::string Joint(int j) const { return model_->joint_names()[static_cast<size_t>(j)]; }

  std::unique_ptr<test::KinematicRobotModel> model_;
  FallRobot robot_;
  std::vector<PlanarSurface> ground_;
  ImpactStage impact_;
  const std::vector<std::string> bodies_ = {"L_foot", "R_foot", "R_hand"};
};

TEST_F(ComplianceStageTest, ALimbsOwnJointsAreOnItsChainAndNotOnTheTorsos) {
  const ComplianceStage stage = Stage(GainStrategy::kZero);
  const LimbJoints& own = stage.limb_joints();
  ASSERT_EQ(own.size(), robot_.limbs.size());
  EXPECT_EQ(own.at("left_foot").size(), 6u);  // The leg's six joints.
  for (int j : own.at("left_foot")) EXPECT_EQ(Joint(j).rfind("L_", 0), 0u) << Joint(j);
  // A hand's: its arm and wrist joints, every arm joint of the robot file among them.
  for (const std::string& arm : robot_.arm_joints[1]) {
    const auto& hand = own.at("right_hand");
    EXPECT_TRUE(std::any_of(hand.begin(), hand.end(), [&](int j) { return Joint(j) == arm; }))
        << arm;
  }
  const std::vector<int> torso = gains::SelectImpactJoints(*model_, {robot_.torso});
  ASSERT_FALSE(torso.empty());
  for (const auto& [limb, joints] : own)
    for (int j : joints)
      EXPECT_FALSE(std::binary_search(torso.begin(), torso.end(), j)) << limb << " " << Joint(j);
}

TEST_F(ComplianceStageTest, OneShotDividesAndZeroZeroesALimbsGainsOnce) {
  const SensorReadings s = test::Readings(*model_);
  for (GainStrategy g : {GainStrategy::kOneShot, GainStrategy::kZero, GainStrategy::kStiff}) {
    ComplianceStage stage = Stage(g);
    ServoCommand cmd = test::Holding(s);
    stage.Start(cmd);
    ControllerLog log;
    stage.Soften("left_knee", 0.5, "test", cmd, log);
    stage.Soften("left_knee", 0.6, "again", cmd, log);
    const std::vector<int>& knee = stage.limb_joints().at("left_knee");
    ASSERT_FALSE(knee.empty());
    for (int j = 0; j < model_->num_joints(); ++j) {
      const bool own = std::find(knee.begin(), knee.end(), j) != knee.end();
      const double K = !own || g == GainStrategy::kStiff ? 100
                       : g == GainStrategy::kOneShot     ? 0.1
                                                         : 0;
      const double B = !own || g == GainStrategy::kStiff ? 10
                       : g == GainStrategy::kOneShot     ? 0.1
                                                         : 0;
      EXPECT_DOUBLE_EQ(cmd.K(j), K) << ToString(g) << " " << Joint(j);
      EXPECT_DOUBLE_EQ(cmd.B(j), B) << ToString(g) << " " << Joint(j);
    }
    if (g == GainStrategy::kStiff) {
      EXPECT_TRUE(log.events.empty());
    } else {
      ASSERT_EQ(log.events.size(), 1u);
      EXPECT_EQ(log.events[0].what, std::string(ToString(g)) + " gains on left_knee (test)");
    }
  }
}

TEST_F(ComplianceStageTest, OnlyLimbsPredictedWithinTheLeadTimeAreSoftened) {
  ComplianceStage stage = Stage(GainStrategy::kZero);
  const SensorReadings s = test::Readings(*model_);
  ServoCommand cmd = test::Holding(s);
  stage.Start(cmd);
  detection::ImpactPrediction p;
  p.limbs.resize(3);
  p.limbs[0].time_to_impact = 0.010;  // Within 12.5 ms.
  p.limbs[1].time_to_impact = 0.020;
  p.limbs[2].time_to_impact = 0;
  p.limbs[2].touching = true;
  ControllerLog log;
  stage.SoftenBeforeImpact(0.3, p, {"left_hand", "right_hand", "left_foot"}, cmd, log);
  EXPECT_EQ(stage.softened(), (std::set<std::string>{"left_hand"}));
  ASSERT_EQ(log.events.size(), 1u);
  EXPECT_EQ(log.events[0].what, "zero gains on left_hand (impact predicted in 10.0 ms)");
}

TEST_F(ComplianceStageTest, ALandedLimbsReferencesAreItsConfigurationAndAdaptiveSetsItsGains) {
  SensorReadings s = test::Readings(*model_, 1.0);
  s.contact_bodies = &bodies_;
  ContactSample foot, hand;
  foot.contact_body = 0;
  foot.point_W = model_->PointPosition("L_sole", Eigen::Vector3d::Zero());
  foot.normal_force = 300;
  hand.contact_body = 2;
  hand.point_W =
      model_->PointPosition(robot_.limb("right_hand").frame, robot_.limb("right_hand").point);
  hand.normal_force = 80;
  s.contacts = {foot};
  impact_.RecordSupports(s);
  s.contacts = {foot, hand};
  const int n = model_->num_joints();
  for (GainStrategy g : {GainStrategy::kStiff, GainStrategy::kZero, GainStrategy::kAdaptive}) {
    ComplianceStage stage = Stage(g);
    ServoCommand cmd = test::Holding(s);
    stage.Start(cmd);
    ServoReferences refs{Eigen::VectorXd::Constant(n, 0.7), Eigen::VectorXd::Constant(n, 1),
                         Eigen::VectorXd::Constant(n, 0.7)};
    ControllerLog log;
    const bool adaptive = stage.Land(s, *model_, impact_, refs, cmd, log);
    EXPECT_EQ(adaptive, g == GainStrategy::kAdaptive) << ToString(g);
    const std::vector<int>& own = stage.limb_joints().at("right_hand");
    for (int j = 0; j < n; ++j) {
      const bool moved = g != GainStrategy::kStiff && std::count(own.begin(), own.end(), j);
      EXPECT_EQ(refs.q_ref(j), moved ? s.q(j) : 0.7) << ToString(g) << " " << Joint(j);
      EXPECT_EQ(refs.qd_ref(j), moved ? 0 : 1) << ToString(g) << " " << Joint(j);
      EXPECT_EQ(refs.q_impact(j), moved ? s.q(j) : 0.7) << ToString(g) << " " << Joint(j);
    }
    EXPECT_EQ(stage.landed().size(), g == GainStrategy::kStiff ? 0u : 1u);
    if (!adaptive) continue;
    // Eq. 3.22–3.26 over the right arm: one solve, new gains on its joints only.
    stage.SolveAdaptive(s, *model_, refs.q_ref, nullptr, 0.6, "", cmd, log);
    EXPECT_EQ(log.qp_solves, 1);
    EXPECT_EQ(log.qp_failures, 0) << (log.events.empty() ? "" : log.events.back().what);
    for (int j = 0; j < n; ++j) {
      if (!std::count(own.begin(), own.end(), j)) {
        EXPECT_EQ(cmd.K(j), 100) << Joint(j);
      }
    }
    EXPECT_TRUE(cmd.K.allFinite());
    EXPECT_TRUE(cmd.B.allFinite());
  }
}

TEST(GainStrategy, NamesRoundTrip) {
  for (GainStrategy g : {GainStrategy::kStiff, GainStrategy::kOneShot, GainStrategy::kZero,
                         GainStrategy::kAdaptive, GainStrategy::kAdaptiveMpc})
    EXPECT_EQ(ParseGainStrategy(ToString(g)), g);
  EXPECT_EQ(ParseGainStrategy("floppy"), std::nullopt);
  EXPECT_TRUE(UsesAdaptiveQp(GainStrategy::kAdaptiveMpc));
  EXPECT_FALSE(UsesAdaptiveQp(GainStrategy::kZero));
}

TEST_F(ComplianceStageTest, GainsServoBoundsEachJointsGainsByItsInertiaAndThePeriod) {
  ComplianceConfig c;
  c.gains = GainStrategy::kAdaptive;
  const ComplianceStage plain(c, robot_, *model_, "goldfarb_idnani", 0.005);
  ASSERT_NE(plain.adaptive(), nullptr);
  EXPECT_EQ(plain.adaptive()->settings().max_stiffness_per_joint.size(), 0);  // Eq. 3.24's K̄.
  c.servo_bounds = true;
  const ComplianceStage bounded(c, robot_, *model_, "goldfarb_idnani", 0.005);
  const gains::AdaptiveQpSettings& a = bounded.adaptive()->settings();
  const int nj = model_->num_joints(), off = model_->joint_velocity_offset();
  ASSERT_EQ(a.max_stiffness_per_joint.size(), nj);
  ASSERT_EQ(a.max_damping_per_joint.size(), nj);
  const Eigen::MatrixXd H = model_->MassMatrix();
  int below = 0;
  for (int j = 0; j < nj; ++j) {
    const double I = H(off + j, off + j);
    EXPECT_DOUBLE_EQ(a.max_stiffness_per_joint(j), std::min(a.max_stiffness, 0.5 * I / 25e-6))
        << Joint(j);
    EXPECT_DOUBLE_EQ(a.max_damping_per_joint(j), std::min(a.max_damping, I / 0.005)) << Joint(j);
    below += a.max_stiffness_per_joint(j) < a.max_stiffness;
  }
  EXPECT_GT(below, 0) << "no joint of hrp4like is lighter than the constant bound";
}

}  // namespace
}  // namespace ukemi::fall
