// The impact stage on hrp4like's kinematics (no Simbody): supports and impacts, the limb a
// contact belongs to, the singularity measures' bookkeeping, the impact prediction, and which
// joints keep moving after the first impact.
#include "controller/fall/impact_stage.h"

#include <gtest/gtest.h>

#include "controller/fall/environment.h"
#include "tests/common/kinematic_hrp4like.h"

namespace ukemi::fall {
namespace {

class ImpactStageTest : public ::testing::Test {
 protected:
  ImpactStageTest()
      : model_(test::StandingHrp4like()),
        robot_(test::Hrp4likeFallRobot(*model_)),
        ground_(PlanarSurfaces({SurfaceSpec{}})) {}

  ImpactStage Stage(ImpactConfig config = {}) const {
    return ImpactStage(config, robot_, ground_, *model_, Eigen::Vector3d(0, 0, -9.81));
  }
  /// A contact of `force` N on body `body` (an index of bodies_) at `limb`'s impact point.
  ContactSample At(int body, const std::string& limb, double force) const {
    ContactSample c;
    c.contact_body = body;
    c.point_W = model_->PointPosition(robot_.limb(limb).frame, robot_.limb(limb).point);
    c.normal_force = force;
    return c;
  }
  SensorReadings Readings(double t, std::vector<ContactSample> contacts) const {
    SensorReadings s = test::Readings(*model_, t);
    s.contact_bodies = &bodies_;
    s.contacts = std::move(contacts);
    return s;
  }

  std::unique_ptr<test::KinematicRobotModel> model_;
  FallRobot robot_;
  std::vector<PlanarSurface> ground_;
  const std::vector<std::string> bodies_ = {"L_foot", "R_foot", "R_hand", "L_hand", "torso"};
};

TEST_F(ImpactStageTest, TheBodiesTouchingAtDetectionAreSupportsNotImpacts) {
  ImpactStage stage = Stage();
  stage.RecordSupports(Readings(0, {At(0, "left_foot", 300), At(1, "right_foot", 0.5)}));
  EXPECT_FALSE(stage.IsImpact(At(0, "left_foot", 300)));  // A support.
  EXPECT_TRUE(stage.IsImpact(At(1, "right_foot", 300)));  // Not loaded at detection.
  EXPECT_TRUE(stage.IsImpact(At(2, "right_hand", 40)));
  EXPECT_FALSE(stage.IsImpact(At(2, "right_hand", 0.9)));  // Under 1 N.
  EXPECT_FALSE(stage.IsImpact(At(-1, "right_hand", 40)));  // Not a robot body.
  // The cue: only a falling tick counts impact contacts.
  ImpactStage cues = Stage();
  cues.RecordSupports(Readings(0, {At(0, "left_foot", 300)}));
  double size = 0;
  EXPECT_EQ(cues.UpdateCues(Readings(0.005, {At(2, "right_hand", 40)}), false, &size),
            detection::ImpactCue::kNone);
  EXPECT_EQ(cues.UpdateCues(Readings(0.010, {At(2, "right_hand", 40)}), true, &size),
            detection::ImpactCue::kContact);
  EXPECT_EQ(size, 40);
}

TEST_F(ImpactStageTest, AContactBelongsToTheLimbWhoseChainHoldsItsBodyElseTheNearest) {
  const ImpactStage stage = Stage();
  const SensorReadings s = Readings(0, {});
  // On R_hand, but at the left hand's point: the body decides.
  EXPECT_EQ(stage.LimbOf(s, *model_, At(2, "left_hand", 10))->name, "right_hand");
  // The torso is on no limb's chain: the nearest impact point within 15 cm.
  EXPECT_EQ(stage.LimbOf(s, *model_, At(4, "left_knee", 10))->name, "left_knee");
  ContactSample far = At(4, "left_knee", 10);
  far.point_W += Eigen::Vector3d(0, 0, 0.3);
  EXPECT_EQ(stage.LimbOf(s, *model_, far), nullptr);
}

TEST_F(ImpactStageTest, EachLimbIsMeasuredOnceAndTwoLimbsCloseALoop) {
  ImpactStage stage = Stage();
  stage.RecordSupports(Readings(0, {At(0, "left_foot", 300), At(1, "right_foot", 300)}));
  ServoReferences refs{Eigen::VectorXd::Constant(model_->num_joints(), 0.2), {}, {}};
  ControllerLog log;
  const SensorReadings first = Readings(1.0, {At(2, "right_hand", 80)});
  stage.Begin(first, *model_, detection::ImpactCue::kContact, 80, refs, log);
  EXPECT_EQ(stage.impact_time(), 1.0);
  EXPECT_EQ(refs.q_impact, refs.q_ref);
  EXPECT_TRUE(stage.HandLanded(1));
  EXPECT_FALSE(stage.HandLanded(0));
  ASSERT_EQ(log.events.size(), 2u);
  EXPECT_EQ(log.events[0].what.rfind("impact on right_hand: Def. 1 angle ", 0), 0u)
      << log.events[0].what;
  EXPECT_EQ(log.events[1].what, "impact (contact: 80 N)");
  ASSERT_TRUE(log.min_singularity_angle_deg.has_value());
  const double first_angle = *log.min_singularity_angle_deg;
  // Again: already measured, nothing new.
  stage.MeasureLaterLimbs(Readings(1.1, {At(2, "right_hand", 80)}), *model_, log);
  EXPECT_EQ(log.events.size(), 2u);
  // The left hand lands too: its Def. 1 angle, then Eq. 2.1 over both hands.
  stage.MeasureLaterLimbs(Readings(1.2, {At(2, "right_hand", 80), At(3, "left_hand", 60)}), *model_,
                          log);
  EXPECT_TRUE(stage.HandLanded(0));
  ASSERT_EQ(log.events.size(), 4u);
  EXPECT_EQ(log.events[2].what.rfind("impact on left_hand: Def. 1 angle ", 0), 0u);
  EXPECT_EQ(log.events[3].what.rfind("impact: Eq. 2.1 loop angle ", 0), 0u);
  EXPECT_LE(*log.min_singularity_angle_deg, first_angle);
  // Past 0.3 s from the first impact, later limbs are not measured.
  stage.MeasureLaterLimbs(Readings(1.31, {At(1, "right_foot", 80)}), *model_, log);
  EXPECT_EQ(log.events.size(), 4u);
}

TEST_F(ImpactStageTest, StandingFiniteDifferencesPredictWhatFallingJacobiansDo) {
  // The robot 0.3 m up, at rest then translating down at 1 m/s: standing, the limbs' velocities
  // are finite differences of the ticks' positions; falling, their Jacobians. Both predictors
  // see the same velocities (0, then −1 m/s twice) and predict the same impacts.
  const Pose base = model_->base_pose();
  const Eigen::VectorXd q = model_->joint_q();
  const std::vector<ContactSample> none;
  ImpactStage standing = Stage(), falling = Stage();
  double fd = 0, exact = 0;
  for (int k = 0; k < 3; ++k) {
    Pose up = base;
    up.p.z() += 0.302 - 0.001 * k;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model_->nv());
    v(5) = k == 0 ? 0 : -1;
    model_->SetState(up, q, v);
    fd = standing.PredictImpact(Readings(0.001 * k, none), *model_, false);
    exact = falling.PredictImpact(Readings(0.001 * k, none), *model_, true);
  }
  ASSERT_TRUE(std::isfinite(exact));
  EXPECT_GT(exact, 0);
  EXPECT_NEAR(fd, exact, 1e-8);
  EXPECT_EQ(falling.prediction_names().size(), robot_.limbs.size());
  EXPECT_EQ(falling.prediction().limbs.size(), robot_.limbs.size());
  // From a first sample (no acceleration estimate yet: gravity), twice as fast is sooner.
  const auto first_sample = [&](double speed) {
    ImpactStage fresh = Stage();
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model_->nv());
    v(5) = -speed;
    Pose up = base;
    up.p.z() += 0.3;
    model_->SetState(up, q, v);
    return fresh.PredictImpact(Readings(0, none), *model_, true);
  };
  EXPECT_LT(first_sample(2), first_sample(1));
  EXPECT_TRUE(std::isfinite(first_sample(1)));
}

TEST_F(ImpactStageTest, OnlyTheArmsOfHandsStillInTheAirKeepTheirReferences) {
  ImpactStage stage = Stage();
  stage.RecordSupports(Readings(0, {At(0, "left_foot", 300), At(1, "right_foot", 300)}));
  const int n = model_->num_joints();
  ServoReferences refs{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), {}};
  ControllerLog log;
  stage.Begin(Readings(1.0, {At(2, "right_hand", 80)}), *model_, detection::ImpactCue::kContact, 80,
              refs, log);
  const std::array<bool, 2> both{true, true};
  EXPECT_TRUE(stage.HandsInTheAir(1.2, both));            // The left hand.
  EXPECT_FALSE(stage.HandsInTheAir(1.2, {false, true}));  // It has no landing to reach.
  EXPECT_FALSE(stage.HandsInTheAir(1.31, both));          // After reshape_after_impact_s.
  refs.q_ref.setConstant(0.5);
  refs.qd_ref.setConstant(1);
  stage.HoldAllButAirborneArms(both, refs);
  for (int j = 0; j < n; ++j) {
    const std::string& name = model_->joint_names()[static_cast<size_t>(j)];
    const auto& left = robot_.arm_joints[0];
    const bool left_arm = std::find(left.begin(), left.end(), name) != left.end();
    EXPECT_EQ(refs.q_ref(j), left_arm ? 0.5 : 0.0) << name;
    EXPECT_EQ(refs.qd_ref(j), left_arm ? 1.0 : 0.0) << name;
  }
}

}  // namespace
}  // namespace ukemi::fall
