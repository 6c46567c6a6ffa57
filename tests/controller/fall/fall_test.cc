// The fall controller's parts that need a robot: the robot-side file, the environment's planar
// surfaces, the whole-body QP at a real state, and the hook's phase logic on hand-built sensors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "controller/fall/environment.h"
#include "controller/fall/fall_controller.h"
#include "controller/qp/qp.h"
#include "controller/robot/fall_robot.h"
#include "controller/tasks/tasks.h"
#include "controller/wbc/whole_body_qp.h"
#include "dsl/grammar.h"
#include "engine/common/error.h"
#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/controller_fixtures.h"
#include "tests/common/test_paths.h"

namespace ukemi {
namespace {

std::string Hrp4likeFile() { return test::SourceDir() + "/robots/hrp4like/fall_controller.txt"; }

class Hrp4likeWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new RobotDescription(LoadUrdf(test::Hrp4likeUrdf()));
    WorldSpec spec;
    SurfaceSpec ground;
    ground.name = "ground";
    spec.surfaces.push_back(ground);
    // Half-sitting, standing on the ground.
    spec.robot.posture =
        LoadPosture(test::SourceDir() + "/robots/hrp4like/half_sitting.txt", *robot_);
    world_ = new World(*robot_, spec);
  }
  static void TearDownTestSuite() {
    delete world_;
    delete robot_;
  }
  const RobotModel& model() const { return world_->model(); }
  /// The model's state as sensor readings (standing, no contacts listed).
  SensorReadings Standing() const {
    SensorReadings s;
    s.q = model().joint_q();
    s.qd = model().joint_qd();
    s.com = model().Com();
    return s;
  }
  /// Ticks `c` upright at t = 0, then with the IMU tilted 20° forward at 5 ms (tilt > 15°, §2.5):
  /// the fall is detected and the landing search runs once.
  void TiltForward(fall::FallController& c, SensorReadings& s, ServoCommand& cmd) const {
    s.t = 0;
    s.imu_pose.R.setIdentity();
    c.Tick(s, model(), cmd);
    s.t = 0.005;
    s.imu_pose.R = Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
    s.com_velocity = Eigen::Vector3d(0.5, 0, 0);
    c.Tick(s, model(), cmd);
  }

  static RobotDescription* robot_;
  static World* world_;
};
RobotDescription* Hrp4likeWorld::robot_ = nullptr;
World* Hrp4likeWorld::world_ = nullptr;

TEST_F(Hrp4likeWorld, ReadsTheRobotFile) {
  const fall::FallRobot r = fall::ReadFallRobot(Hrp4likeFile(), model());
  EXPECT_EQ(r.torso, "torso");
  EXPECT_EQ(r.shoulder[0], "L_shoulder");
  EXPECT_EQ(r.limbs.size(), 6u);
  EXPECT_EQ(r.limb("right_hand").frame, "R_hand");
  EXPECT_EQ(r.limb("left_knee").comply, (std::vector<std::string>{"L_HIP_P"}));
  EXPECT_EQ(r.arm_joints[1].size(), 4u);
  EXPECT_DOUBLE_EQ(r.fall_posture.at("L_KNEE_P"), 0.5);
  EXPECT_EQ(r.CollisionPairs().size(), r.avoid.size());
}

TEST_F(Hrp4likeWorld, JointIndexFindsTheRobotFilesJointsAmongTheModels) {
  const fall::FallRobot r = fall::ReadFallRobot(Hrp4likeFile(), model());
  const std::vector<std::string>& names = model().joint_names();
  for (const auto& arm : r.arm_joints)
    for (const auto& joint : arm) {
      const int j = fall::JointIndex(model(), joint);
      ASSERT_GE(j, 0) << joint;
      EXPECT_EQ(names[static_cast<size_t>(j)], joint);
    }
  EXPECT_EQ(fall::JointIndex(model(), names.back()), static_cast<int>(names.size()) - 1);
  EXPECT_EQ(fall::JointIndex(model(), "NO_SUCH_JOINT"), -1);
}

TEST_F(Hrp4likeWorld, ReadsTheArmReshapingKeys) {
  const fall::FallRobot r = fall::ReadFallRobot(Hrp4likeFile(), model());
  EXPECT_EQ(r.elbow[0], "L_ELBOW_P");
  EXPECT_EQ(r.elbow[1], "R_ELBOW_P");
  EXPECT_EQ(r.buttock_frame, "waist");
  EXPECT_TRUE(r.buttock_point.isApprox(Eigen::Vector3d(-0.06, 0, -0.09)));
  EXPECT_DOUBLE_EQ(r.ground_elbow_flexion[0], 1.2);
  EXPECT_DOUBLE_EQ(r.ground_elbow_flexion[1], 1.2);
  // Without `ground_flexion`: Yoshikawa's optimum.
  std::ifstream in(Hrp4likeFile());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = " ground_flexion 1.2";
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key))
    text.erase(at, key.size());
  const fall::FallRobot plain =
      fall::ReadFallRobot(test::WriteTempFile("plain_elbows.txt", text), model());
  EXPECT_DOUBLE_EQ(plain.ground_elbow_flexion[0], M_PI / 2);
  EXPECT_DOUBLE_EQ(plain.ground_elbow_flexion[1], M_PI / 2);
  // Without `flexes` and `straight`: the sign from the limits (0), straight at q = 0.
  EXPECT_EQ(r.elbow_flexes[0], 0);
  EXPECT_EQ(r.elbow_straight[0], 0.0);
  // The clauses in any order, for an elbow bent at q = 0 that flexes toward q < 0.
  text +=
      "elbow left L_ELBOW_P straight 1.5 flexes - ground_flexion 1.1\n"
      "elbow right R_ELBOW_P flexes +\n";
  const fall::FallRobot clauses =
      fall::ReadFallRobot(test::WriteTempFile("elbow_clauses.txt", text), model());
  EXPECT_EQ(clauses.elbow_flexes[0], -1);
  EXPECT_DOUBLE_EQ(clauses.elbow_straight[0], 1.5);
  EXPECT_DOUBLE_EQ(clauses.ground_elbow_flexion[0], 1.1);
  EXPECT_EQ(clauses.elbow_flexes[1], 1);
  EXPECT_DOUBLE_EQ(clauses.elbow_straight[1], 0.0);
}

TEST_F(Hrp4likeWorld, RobotFileErrorsPointAtTheText) {
  const std::string path =
      test::WriteTempFile("bad_fall_controller.txt", "torso torso\nshoulder left L_shoulderr\n");
  try {
    fall::ReadFallRobot(path, model());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.Format(), path +
                              ":2:15: error: the robot has no frame 'L_shoulderr'\n"
                              "  shoulder left L_shoulderr\n"
                              "                ^~~~~~~~~~~\n"
                              "  hint: a body, merged link or named frame of the URDF\n");
  }
  const std::string bad_number = test::WriteTempFile("bad_number.txt", "torso_up 0 0 up\n");
  EXPECT_THROW(fall::ReadFallRobot(bad_number, model()), InputError);
  const std::string bad_elbow = test::WriteTempFile("bad_elbow.txt", "elbow left L_ELBOW\n");
  try {
    fall::ReadFallRobot(bad_elbow, model());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.Format().find(":1:12: error: the robot has no movable joint 'L_ELBOW'"),
              std::string::npos)
        << e.Format();
  }
  const std::pair<const char*, const char*> bad_flexion[] = {
      {"elbow left L_ELBOW_P flexion 1.2\n",
       ":1:22: error: expected 'ground_flexion F', 'flexes +' or 'flexes -', 'straight Q', or the "
       "end of the line"},
      {"elbow left L_ELBOW_P ground_flexion\n",
       "error: expected the elbow's flexion on the ground [rad]"},
      {"elbow left L_ELBOW_P ground_flexion 2\n",
       ":1:37: error: expected a flexion in (0, pi/2] rad"},
      {"elbow left L_ELBOW_P ground_flexion 0\n",
       ":1:37: error: expected a flexion in (0, pi/2] rad"},
      {"elbow left L_ELBOW_P ground_flexion 1 more\n",
       ":1:39: error: expected 'ground_flexion F', 'flexes +' or 'flexes -', 'straight Q'"},
      {"elbow left L_ELBOW_P flexes\n", "error: expected + or -: the sign of q that flexes"},
      {"elbow left L_ELBOW_P flexes up\n",
       ":1:29: error: expected + or -: the sign of q that flexes the elbow"},
      {"elbow left L_ELBOW_P straight\n",
       "error: expected the joint's q where the arm is straight [rad]"},
      {"elbow left L_ELBOW_P straight pi\n", ":1:31: error: "}};
  for (const auto& [text, want] : bad_flexion) {
    const std::string file = test::WriteTempFile("bad_flexion.txt", text);
    try {
      fall::ReadFallRobot(file, model());
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(e.Format().find(want), std::string::npos) << e.Format();
    }
  }
  const std::string bad_buttock =
      test::WriteTempFile("bad_buttock.txt", "buttock waist -0.06 0 -0.09 extra\n");
  EXPECT_THROW(fall::ReadFallRobot(bad_buttock, model()), InputError);
  const std::string missing = test::WriteTempFile("missing.txt", "torso torso\n");
  try {
    fall::ReadFallRobot(missing, model());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.Format().find("does not give the left shoulder"), std::string::npos) << e.Format();
  }
}

TEST(FallRobotFile, FoundBesideTheUrdfThenInTheRobotDirs) {
  EXPECT_EQ(fall::FindFallRobotFile(test::Hrp4likeUrdf(), {}), Hrp4likeFile());
  // JVRC-1 is used as distributed: its file lives in this repo's robots/<urdf stem>/.
  EXPECT_EQ(fall::FindFallRobotFile(test::Jvrc1Urdf(), {}), "");
  EXPECT_EQ(fall::FindFallRobotFile(test::Jvrc1Urdf(), {test::SourceDir() + "/robots"}),
            test::SourceDir() + "/robots/jvrc1/fall_controller.txt");
}

TEST(Environment, BoxFacesPointOutwardWithTheirRectangles) {
  SurfaceSpec box;
  box.name = "crate";
  box.kind = SurfaceKind::kBox;
  box.position = Eigen::Vector3d(1, 0, 0.2);
  box.size = Eigen::Vector3d(0.4, 0.6, 0.4);
  box.R_WS = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  SurfaceSpec ground;
  ground.name = "ground";
  const std::vector<PlanarSurface> s = fall::PlanarSurfaces({ground, box});
  ASSERT_EQ(s.size(), 6u);  // The ground and five faces (no bottom).
  EXPECT_TRUE(s[0].polygon.empty());
  EXPECT_EQ(s[1].name, "crate/top");
  EXPECT_NEAR(s[1].origin.z(), 0.4, 1e-12);
  for (size_t i = 1; i < s.size(); ++i) {
    EXPECT_NEAR((s[i].u.cross(s[i].v) - s[i].normal).norm(), 0, 1e-12) << s[i].name;
    // Outward: the box center is behind every face.
    EXPECT_LT(s[i].SignedDistance(box.position), 0) << s[i].name;
    // The face's corners are the box's: every corner within the box's half-extents.
    for (const Eigen::Vector2d& c : s[i].polygon) {
      const Eigen::Vector3d local = box.R_WS.transpose() * (s[i].ToWorld(c) - box.position);
      EXPECT_LE((local.cwiseAbs() - 0.5 * box.size).maxCoeff(), 1e-12) << s[i].name;
    }
  }
  EXPECT_EQ(fall::SupportSurface(s, Eigen::Vector3d(1, 0, 0.9)), 1);  // Above the box: its top.
  EXPECT_EQ(fall::SupportSurface(s, Eigen::Vector3d(3, 0, 0.9)), 0);  // Elsewhere: the ground.
}

TEST(Environment, AGroundLandingIsTheGroundOrAMattressNotAnObstacle) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), ground(0, 0, 0);
  EXPECT_TRUE(fall::GroundLanding(up, Eigen::Vector3d(1.4, 0.2, 0), ground, up, 0.15));
  EXPECT_TRUE(
      fall::GroundLanding(up, Eigen::Vector3d(1.4, 0.2, 0.12), ground, up, 0.15));  // Mattress.
  EXPECT_FALSE(fall::GroundLanding(up, Eigen::Vector3d(0.9, 0.2, 0.2), ground, up, 0.15));  // Box.
  EXPECT_FALSE(fall::GroundLanding(up, Eigen::Vector3d(0.9, 0.2, 0.72), ground, up, 0.15));
  // A wall inclined 10° from vertical faces sideways, whatever its height.
  const Eigen::Vector3d wall(-std::cos(10 * M_PI / 180), 0, std::sin(10 * M_PI / 180));
  EXPECT_FALSE(fall::GroundLanding(wall, Eigen::Vector3d(0.7, 0, 0.05), ground, up, 0.15));
  // Standing on a stage 0.5 m high: its top is the ground, the floor below is not higher.
  EXPECT_TRUE(
      fall::GroundLanding(up, Eigen::Vector3d(1, 0, 0.5), Eigen::Vector3d(0, 0, 0.5), up, 0.15));
  // A slope of 25° still faces up; one of 35° does not.
  const auto tilted = [](double deg) {
    return Eigen::Vector3d(std::sin(deg * M_PI / 180), 0, std::cos(deg * M_PI / 180));
  };
  EXPECT_TRUE(fall::GroundLanding(tilted(25), Eigen::Vector3d(1, 0, 0), ground, up, 0.15));
  EXPECT_FALSE(fall::GroundLanding(tilted(35), Eigen::Vector3d(1, 0, 0), ground, up, 0.15));
  // What a hand is pulled up onto: a face within 30° of up, whatever its height.
  EXPECT_TRUE(fall::FacesUp(up, up));
  EXPECT_TRUE(fall::FacesUp(tilted(25), up));
  EXPECT_FALSE(fall::FacesUp(tilted(35), up));
  EXPECT_FALSE(fall::FacesUp(wall, up));
  EXPECT_FALSE(fall::FacesUp(-up, up));  // A table's underside.
}

TEST(QpBackends, TheGrammarOffersExactlyTheBuiltBackends) {
  std::vector<std::string> grammar;
  for (const StatementSpec& st : Grammar())
    for (const ClauseSpec& c : st.clauses)
      if (c.key == "qp")
        for (auto name : c.value.choices) grammar.emplace_back(name);
  EXPECT_EQ(grammar, qp::QpBackends());
}

TEST_F(Hrp4likeWorld, WholeBodyQpAtTheStandingStateIsFeasibleAndConsistent) {
  const RobotModel& m = model();
  // Supporting contacts at the sole corners.
  std::vector<wbc::SupportContact> contacts;
  for (const char* foot : {"L_foot", "R_foot"}) {
    wbc::SupportContact c;
    c.frame = foot;
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(0.13, 0.06, -0.093), Eigen::Vector3d(-0.09, 0.06, -0.093),
          Eigen::Vector3d(-0.09, -0.06, -0.093)})
      c.points_W.push_back(m.PointPosition(foot, p));
    contacts.push_back(c);
  }
  tasks::PostureTask posture(m, m.joint_q());
  tasks::ComTask com(m.Com() + Eigen::Vector3d(0, 0, -0.05));
  com.weight = 10;
  wbc::WholeBodyQp builder(wbc::WbcSettings{});
  const wbc::WbcProblem p = builder.Build(m, {&posture, &com}, contacts, {});
  EXPECT_EQ(p.num_lambda, 2 * 3 * 4);
  EXPECT_EQ(p.num_equalities, 6 + 2 * 2);
  auto solver = qp::MakeQpSolver("goldfarb_idnani");
  const qp::QpResult r = solver->Solve(p.qp);
  ASSERT_TRUE(r.ok()) << qp::ToString(r.status);
  EXPECT_LT(qp::ConstraintViolation(p.qp, r.x), 1e-8);
  // Eq. 1.1 on the floating base: H_b q̈ + c_b = (JᵀGλ)_b; the contact forces hold the weight.
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (int k = 0; k < p.num_lambda; ++k)
    f += r.x(p.nv + k) * p.generator_dirs[static_cast<size_t>(k)];
  EXPECT_NEAR(f.z(), m.total_mass() * 9.81, 0.05 * m.total_mass() * 9.81);
  // The CoM task asks for a downward CoM acceleration: the QP's accelerations give one.
  const Eigen::VectorXd qdd = r.x.head(p.nv);
  EXPECT_LT((m.ComJacobian() * qdd).z() + m.ComJdotV().z(), 0);
}

TEST_F(Hrp4likeWorld, SelfCollisionRowsNeverAskCapsulesToSeparateWithinOnePeriod) {
  const RobotModel& m = model();  // At rest: v = 0.
  wbc::WbcSettings settings;
  // Capsules on the torso and the left forearm, at distance d (the forearm's capsule sized so).
  const auto row_lower = [&](double d) {
    wbc::Capsule torso{"torso", Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0, 0, 0.25), 0.12};
    wbc::Capsule arm{"L_forearm", Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -0.2), 0.01};
    arm.radius += wbc::CapsuleDistance(m, torso, arm) - d;
    EXPECT_NEAR(wbc::CapsuleDistance(m, torso, arm), d, 1e-12);
    tasks::PostureTask posture(m, m.joint_q());
    const wbc::WbcProblem p =
        wbc::WholeBodyQp(settings).Build(m, {&posture}, {}, {wbc::CollisionPair{torso, arm}});
    EXPECT_EQ(p.qp.C.rows(), p.num_inequalities);
    return p.qp.c_lower(p.qp.C.rows() - 1);  // The collision row is the last inequality.
  };
  // Inside the interaction distance and beyond the safety one: approach at a damped speed,
  // ξ (d − d_s)/(d_i − d_s), i.e. a negative bound on d̈ at v = 0 (−ξ·0.5/Δt at mid-way).
  const double mid = 0.5 * (settings.collision_interaction + settings.collision_safety);
  EXPECT_NEAR(row_lower(mid), -0.5 * settings.collision_damping / settings.dt, 1e-9);
  // At and inside the safety distance, and overlapping: no approach, and no separation asked.
  for (double d : {settings.collision_safety, 0.01, -0.03}) EXPECT_NEAR(row_lower(d), 0, 1e-9) << d;
}

TEST_F(Hrp4likeWorld, AJointsOwnLimitBandBoundsOnlyThatJoint) {
  const RobotModel& m = model();  // At rest: v = 0.
  tasks::PostureTask posture(m, m.joint_q());
  const wbc::WbcSettings plain;
  const wbc::WbcProblem p0 = wbc::WholeBodyQp(plain).Build(m, {&posture}, {}, {});
  // L_SHOULDER_R, d from its lower stop: a band of its own that d lies in, a third of the way
  // from its safety distance: the speed toward the stop is bounded by ξ (d − d_s)/(d_i − d_s).
  const auto& names = m.joint_names();
  const auto j = std::find(names.begin(), names.end(), "L_SHOULDER_R") - names.begin();
  const double d = m.joint_q()(j) - m.joint_lower()(j);
  ASSERT_GT(d, plain.limit_interaction);  // The common band does not reach it.
  wbc::WbcSettings own = plain;
  const auto nj = static_cast<Eigen::Index>(names.size());
  own.joint_limit_interaction = Eigen::VectorXd::Constant(nj, plain.limit_interaction);
  own.joint_limit_safety = Eigen::VectorXd::Constant(nj, plain.limit_safety);
  own.joint_limit_interaction(j) = d + 0.1;
  own.joint_limit_safety(j) = d - 0.05;
  const wbc::WbcProblem p1 = wbc::WholeBodyQp(own).Build(m, {&posture}, {}, {});
  const Eigen::Index off = m.joint_velocity_offset();  // q̈ of the joints after the base.
  EXPECT_NEAR(p1.qp.x_lower(off + j), -plain.limit_damping * (0.05 / 0.15) / plain.dt, 1e-9);
  EXPECT_LT(p0.qp.x_lower(off + j), p1.qp.x_lower(off + j));
  // Every other bound is the common band's.
  for (Eigen::Index k = 0; k < p0.qp.x_lower.size(); ++k) {
    if (k == off + j) continue;
    EXPECT_EQ(p0.qp.x_lower(k), p1.qp.x_lower(k)) << k;
    EXPECT_EQ(p0.qp.x_upper(k), p1.qp.x_upper(k)) << k;
  }
}

// §3.2.1 after the first hand lands: the landed hand keeps the landing it reached for (the
// report compares it with where it touched), and its contact is not the stick's pivot (the
// other hand's MPIP would jump to its own arm's length ahead of it).
TEST_F(Hrp4likeWorld, ALandedHandKeepsItsLandingAndIsNotTheSticksPivot) {
  const std::vector<std::string> bodies = {"R_hand"};
  SensorReadings s = Standing();
  s.contact_bodies = &bodies;
  const ServoCommand cmd0 = test::Holding(s);
  auto fall = [&](fall::FallController& c, ServoCommand& cmd) {
    s.contacts.clear();
    TiltForward(c, s, cmd);
    ASSERT_EQ(c.phase(), "falling");
  };
  const auto landing_of = [](const ControllerLog& log, const std::string& limb) {
    for (const ControllerLog::Landing& l : log.landings)
      if (l.limb == limb) return l;
    ADD_FAILURE() << "no landing for " << limb;
    return ControllerLog::Landing{};
  };
  fall::FallControllerConfig config;
  const fall::FallRobot robot = fall::ReadFallRobot(Hrp4likeFile(), model());
  const std::vector<PlanarSurface> ground = fall::PlanarSurfaces({SurfaceSpec{}});

  fall::FallController before(config, robot, ground, model());
  ServoCommand cmd = cmd0;
  fall(before, cmd);
  ControllerLog chosen;
  before.Finish(chosen);
  const ControllerLog::Landing left0 = landing_of(chosen, "left_hand");
  const ControllerLog::Landing right0 = landing_of(chosen, "right_hand");

  fall::FallController after(config, robot, ground, model());
  cmd = cmd0;
  fall(after, cmd);
  // The right hand lands 1 m ahead of the feet, then the left hand's search runs again.
  ContactSample hand;
  hand.contact_body = 0;
  hand.point_W = Eigen::Vector3d(1.0, -0.2, 0);
  hand.normal_force = 200;
  s.contacts = {hand};
  for (double t : {0.010, 0.015}) {
    s.t = t;
    after.Tick(s, model(), cmd);
    EXPECT_EQ(after.phase(), "impact");
  }
  ControllerLog log;
  after.Finish(log);
  const ControllerLog::Landing left = landing_of(log, "left_hand");
  const ControllerLog::Landing right = landing_of(log, "right_hand");
  EXPECT_EQ(right.bip, right0.bip);
  EXPECT_EQ(right.chosen_at_s, right0.chosen_at_s);
  EXPECT_GT(left.chosen_at_s, left0.chosen_at_s);  // Searched again after the landing...
  // ... about the feet still: pivoting on the hand put it 1.29 m farther.
  EXPECT_LT((left.bip - left0.bip).norm(), 0.05)
      << left.bip.transpose() << " vs " << left0.bip.transpose();
}

TEST_F(Hrp4likeWorld, HandsReachingARaisedTopConvergeFasterUnlessPulledUp) {
  SensorReadings s = Standing();
  SurfaceSpec ground;
  ground.name = "ground";
  const SurfaceSpec box = test::RaisedCrate();
  const fall::FallRobot robot = fall::ReadFallRobot(Hrp4likeFile(), model());
  const auto falling = [&](fall::FallController& c) {
    ServoCommand cmd = test::Holding(s);
    TiltForward(c, s, cmd);
    ASSERT_EQ(c.phase(), "falling");
    ControllerLog log;
    c.Finish(log);
    ASSERT_EQ(log.landings.size(), 2u);
  };
  fall::FallControllerConfig config;
  const fall::FallWeights& w = config.reshaping.weights;
  ASSERT_NE(w.raised_stiffness, w.hand_stiffness);
  ASSERT_NE(w.raised_stiffness, w.arm_stiffness);
  ASSERT_NE(w.raised_hand_position, w.hand_position);
  fall::FallController onto_box(config, robot, fall::PlanarSurfaces({ground, box}), model());
  EXPECT_EQ(onto_box.hand_task(0), nullptr);  // No fall yet.
  falling(onto_box);
  fall::FallController onto_ground(config, robot, fall::PlanarSurfaces({ground}), model());
  falling(onto_ground);
  fall::FallControllerConfig pulled = config;
  pulled.reshaping.raised_aim_height = 0.2;
  fall::FallController pulled_up(pulled, robot, fall::PlanarSurfaces({ground, box}), model());
  falling(pulled_up);
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(onto_box.hand_task(side)->stiffness, w.raised_stiffness);
    EXPECT_EQ(onto_box.hand_task(side)->weight, w.raised_hand_position);
    EXPECT_EQ(onto_box.arm_task(side)->stiffness, w.raised_stiffness);
    for (const fall::FallController* c : {&onto_ground, &pulled_up}) {
      EXPECT_EQ(c->hand_task(side)->stiffness, w.hand_stiffness);
      EXPECT_EQ(c->hand_task(side)->weight, w.hand_position);
      EXPECT_EQ(c->arm_task(side)->stiffness, w.arm_stiffness);
    }
  }
}

TEST_F(Hrp4likeWorld, ControllerDetectsATiltAndCommandsFiniteReferences) {
  fall::FallControllerConfig config;
  fall::FallController c(config, fall::ReadFallRobot(Hrp4likeFile(), model()),
                         fall::PlanarSurfaces({SurfaceSpec{}}), model());
  // Workspaces were built from the sampled arm configurations.
  EXPECT_FALSE(c.workspace(0).front.empty());
  EXPECT_FALSE(c.workspace(1).hull.empty());
  SensorReadings s = Standing();
  ServoCommand cmd = test::Holding(s);
  c.Tick(s, model(), cmd);
  EXPECT_EQ(c.phase(), "standing");
  EXPECT_EQ(cmd.q_ref, s.q);  // Standing: the posture is held.
  // The IMU tilted 20° forward: a fall (tilt > 15°, §2.5).
  s.t = 0.005;
  s.imu_pose.R = Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  s.com_velocity = Eigen::Vector3d(0.5, 0, 0);
  c.Tick(s, model(), cmd);
  EXPECT_EQ(c.phase(), "falling");
  EXPECT_TRUE(cmd.q_ref.allFinite());
  EXPECT_TRUE(cmd.qd_ref.allFinite());
  ControllerLog log;
  c.Finish(log);
  EXPECT_EQ(log.qp_solves, 1);
  EXPECT_EQ(log.qp_failures, 0);
  ASSERT_FALSE(log.events.empty());
  EXPECT_NE(log.events.front().what.find("fall detected"), std::string::npos);
}

}  // namespace
}  // namespace ukemi
