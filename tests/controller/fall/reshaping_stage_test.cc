// The reshaping stage on hrp4like's kinematics (no Simbody): the tasks at detection, the fall
// type and the torso's target, the pre-impact posture, the landing search and the hand targets,
// raised tops, and a landed hand keeping its landing.
#include "controller/fall/reshaping_stage.h"

#include <gtest/gtest.h>

#include "controller/fall/environment.h"
#include "tests/common/kinematic_hrp4like.h"

namespace ukemi::fall {
namespace {

/// d^f along `dir` (world, horizontal) at the angle θ from the torso's heading [rad].
detection::FallDirection Toward(const Eigen::Vector3d& dir, double theta) {
  detection::FallDirection d;
  d.source = detection::FallDirectionSource::kComDisplacement;
  d.d_f_W = dir.normalized();
  d.theta = theta;
  return d;
}

class ReshapingStageTest : public ::testing::Test {
 protected:
  ReshapingStageTest()
      : model_(test::StandingHrp4like()), robot_(test::Hrp4likeFallRobot(*model_)) {
    SurfaceSpec ground;
    ground.name = "ground";
    const SurfaceSpec box = test::RaisedCrate();
    ground_ = PlanarSurfaces({ground});
    crate_ = PlanarSurfaces({ground, box});
  }

  /// A stage over `surfaces`, started at the standing state.
  std::unique_ptr<ReshapingStage> Started(const std::vector<PlanarSurface>& surfaces,
                                          ReshapingConfig config = {}) {
    auto stage = std::make_unique<ReshapingStage>(config, Eigen::Vector3d(0, 0, -9.81), robot_,
                                                  surfaces, *model_, log_);
    s_ = test::Readings(*model_, 0.1);
    stage->Start(s_, *model_, s_.q);
    return stage;
  }
  double PostureTarget(ReshapingStage& stage, const std::string& joint) const {
    return stage.posture()->target()(JointIndex(*model_, joint));
  }

  std::unique_ptr<test::KinematicRobotModel> model_;
  FallRobot robot_;
  std::vector<PlanarSurface> ground_, crate_;
  SensorReadings s_;
  ControllerLog log_;
};

TEST_F(ReshapingStageTest, AtDetectionOnlyThePostureActsAndTheComTargetIsLowered) {
  const auto stage = Started(ground_);
  EXPECT_TRUE(log_.events.empty());  // Both workspaces were built.
  EXPECT_FALSE(stage->workspace(0).hull.empty());
  const std::vector<const tasks::Task*> tasks = stage->Tasks();
  ASSERT_EQ(tasks.size(), 9u);
  for (const tasks::Task* t : tasks) {
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->weight, t == tasks[0] ? 5 : 0) << t->name();
  }
  ReshapingStage& st = *stage;
  EXPECT_EQ(st.posture()->target(), s_.q);
  EXPECT_EQ(st.HasLanding(), (std::array<bool, 2>{false, false}));
  // No direction yet: nothing changes.
  st.Update(s_, *model_, detection::FallDirection{}, {false, false}, log_);
  EXPECT_EQ(st.com()->weight, 0);
  EXPECT_TRUE(log_.fall_type.empty());
}

TEST_F(ReshapingStageTest, TheComLoweringScalesWithTheRobotsStandingHeight) {
  // 0.15 m × h / 0.794475 m, h the CoM's height above the middle of the feet at the start (to
  // the micrometre: 2e-7 m of the lowering at most).
  const Limb &lf = robot_.limb("left_foot"), &rf = robot_.limb("right_foot");
  const auto height = [&] {
    return model_->Com().z() - 0.5 * (model_->PointPosition(lf.frame, lf.point).z() +
                                      model_->PointPosition(rf.frame, rf.point).z());
  };
  // hrp4like standing in half-sitting: 0.15 m.
  EXPECT_NEAR(height(), kHrp4likeStandingHeight, 1e-6);
  const auto standing = Started(ground_);
  EXPECT_NEAR(s_.com.z() - standing->com()->target().z(), 0.15, 2e-7);
  // Crouched (knees and hips bent more), h is lower and the lowering with it.
  Eigen::VectorXd q = model_->joint_q();
  for (const char* side : {"L_", "R_"}) {
    q(JointIndex(*model_, std::string(side) + "KNEE_P")) += 0.6;
    q(JointIndex(*model_, std::string(side) + "HIP_P")) -= 0.3;
    q(JointIndex(*model_, std::string(side) + "ANKLE_P")) -= 0.3;
  }
  model_->SetState(Pose{}, q, Eigen::VectorXd::Zero(model_->nv()));
  const double h = height();
  ASSERT_LT(h, 0.77);
  const auto crouched = Started(ground_);
  EXPECT_NEAR(s_.com.z() - crouched->com()->target().z(), 0.15 * h / kHrp4likeStandingHeight, 2e-7);
}

TEST_F(ReshapingStageTest, AFrontFallFacesTheTorsoToItBendsTheKneesAndTargetsTheGround) {
  auto stage = Started(ground_);
  stage->Update(s_, *model_, Toward(Eigen::Vector3d::UnitX(), 0), {false, false}, log_);
  EXPECT_EQ(log_.fall_type, "front");
  EXPECT_TRUE(stage->front());
  EXPECT_EQ(stage->last_df(), Eigen::Vector3d::UnitX());
  // §3.2.2: the torso's lateral axis along up × d^f (front: facing the fall).
  const tasks::VectorOrientationTask* torso = stage->torso_task();
  EXPECT_EQ(torso->weight, 100);
  EXPECT_EQ(stage->com()->weight, 10);
  // The robot file's offsets on the posture at detection (knees +0.5 rad), inside the limits.
  const int knee = JointIndex(*model_, "L_KNEE_P");
  EXPECT_DOUBLE_EQ(PostureTarget(*stage, "L_KNEE_P"),
                   std::clamp(s_.q(knee) + 0.5, model_->joint_lower()(knee) + 0.05,
                              model_->joint_upper()(knee) - 0.05));
  // Both hands land ahead on the ground; their tasks aim at their BIPs.
  ASSERT_EQ(stage->HasLanding(), (std::array<bool, 2>{true, true}));
  for (int side = 0; side < 2; ++side) {
    const landing::HandLanding& hl = side == 0 ? stage->landing().left : stage->landing().right;
    EXPECT_GT(hl.bip.x(), model_->Com().x()) << side;
    EXPECT_NEAR(hl.bip.z(), 0, 1e-9) << side;
    EXPECT_EQ(stage->hand_task(side)->weight, 30);
    EXPECT_EQ(stage->hand_task(side)->stiffness, 80);
    EXPECT_EQ(stage->arm_task(side)->weight, 50);
    EXPECT_FALSE(stage->ReachesRaised(side));
  }
  // The arms reshape before the search: on the first tick the elbows take Yoshikawa's π/2; from
  // the next, with a landing on the ground in a front fall, the robot file's 1.2 rad.
  EXPECT_NEAR(std::abs(PostureTarget(*stage, "L_ELBOW_P")), M_PI / 2, 1e-12);
  stage->Update(s_, *model_, Toward(Eigen::Vector3d::UnitX(), 0), {false, false}, log_);
  EXPECT_NEAR(std::abs(PostureTarget(*stage, "L_ELBOW_P")), 1.2, 1e-12);
  EXPECT_NEAR(std::abs(PostureTarget(*stage, "R_ELBOW_P")), 1.2, 1e-12);
  ControllerLog landings;
  stage->AppendLandings(landings);
  ASSERT_EQ(landings.landings.size(), 2u);
  EXPECT_EQ(landings.landings[0].chosen_at_s, 0.1);
}

// `elbow ... straight Q flexes -` (fall_controller.txt): flexion is counted from the straight
// arm's q, in the file's direction, not from q = 0 toward the farther limit.
TEST_F(ReshapingStageTest, ElbowFlexionCountsFromTheStraightArmInTheFilesDirection) {
  robot_.elbow_straight[0] = -0.3;
  robot_.elbow_flexes[0] = -1;
  auto stage = Started(ground_);
  stage->Update(s_, *model_, Toward(Eigen::Vector3d::UnitX(), 0), {false, false}, log_);
  EXPECT_NEAR(PostureTarget(*stage, "L_ELBOW_P"), -0.3 - M_PI / 2, 1e-12);
  // The other elbow keeps the rule of the limits: straight at 0, toward the farther limit.
  EXPECT_NEAR(PostureTarget(*stage, "R_ELBOW_P"), -M_PI / 2, 1e-12);
}

TEST_F(ReshapingStageTest, BackAndSideFallsAreTypedOnceAndTheKneesTaskOnlyActsFront) {
  auto back = Started(ground_);
  back->Update(s_, *model_, Toward(-Eigen::Vector3d::UnitX(), M_PI), {false, false}, log_);
  EXPECT_EQ(log_.fall_type, "back");
  EXPECT_FALSE(back->front());
  // Later ticks do not retype the fall.
  back->Update(s_, *model_, Toward(Eigen::Vector3d::UnitX(), 0), {false, false}, log_);
  EXPECT_EQ(log_.fall_type, "back");
  EXPECT_FALSE(back->front());
  const std::vector<const tasks::Task*> tasks = back->Tasks();
  EXPECT_EQ(tasks[6]->weight, 0);  // knees_distance.
  ControllerLog side_log;
  auto side = std::make_unique<ReshapingStage>(ReshapingConfig{}, Eigen::Vector3d(0, 0, -9.81),
                                               robot_, ground_, *model_, side_log);
  side->Start(s_, *model_, s_.q);
  side->Update(s_, *model_, Toward(Eigen::Vector3d::UnitY(), M_PI / 2), {false, false}, side_log);
  EXPECT_EQ(side_log.fall_type, "side (turned front)");
  EXPECT_EQ(side->Tasks()[6]->weight, 20);
}

TEST_F(ReshapingStageTest, HandsReachingARaisedTopConvergeFasterUnlessPulledUp) {
  auto onto_box = Started(crate_);
  onto_box->Update(s_, *model_, Toward(Eigen::Vector3d::UnitX(), 0), {false, false}, log_);
  ReshapingConfig pull;
  pull.raised_aim_height = 0.2;
  auto pulled = Started(crate_, pull);
  pulled->Update(s_, *model_, Toward(Eigen::Vector3d::UnitX(), 0), {false, false}, log_);
  for (int side = 0; side < 2; ++side) {
    EXPECT_TRUE(onto_box->OnRaisedTop(side));
    EXPECT_TRUE(onto_box->ReachesRaised(side));
    EXPECT_EQ(onto_box->hand_task(side)->weight, 60);
    EXPECT_EQ(onto_box->hand_task(side)->stiffness, 300);
    EXPECT_EQ(onto_box->arm_task(side)->stiffness, 300);
    EXPECT_TRUE(pulled->RaisedHand(side));
    EXPECT_FALSE(pulled->ReachesRaised(side));
    EXPECT_EQ(pulled->hand_task(side)->stiffness, 80);
  }
  // Both on the crate's top: their BIPs at least hands_apart apart across the body.
  const landing::LandingResult& l = onto_box->landing();
  ASSERT_EQ(l.left.surface, l.right.surface);
  EXPECT_GE(std::abs(l.left.bip.y() - l.right.bip.y()), 0.2 - 1e-9);
}

TEST_F(ReshapingStageTest, ALandedHandKeepsItsLanding) {
  auto stage = Started(ground_);
  stage->Update(s_, *model_, Toward(Eigen::Vector3d::UnitX(), 0), {false, false}, log_);
  const landing::HandLanding right = stage->landing().right;
  SensorReadings later = s_;
  later.t = 0.2;
  stage->Update(later, *model_, Toward(Eigen::Vector3d(1, 0.3, 0), 0.3), {false, true}, log_);
  EXPECT_EQ(stage->landing().right.bip, right.bip);
  ControllerLog landings;
  stage->AppendLandings(landings);
  ASSERT_EQ(landings.landings.size(), 2u);
  EXPECT_EQ(landings.landings[0].chosen_at_s, 0.2);  // The left hand searched again.
  EXPECT_EQ(landings.landings[1].chosen_at_s, 0.1);
}

}  // namespace
}  // namespace ukemi::fall
