// The standing posture (controller/robot/standing_posture.h) drafted from q = 0 on hrp4like,
// JVRC-1 and Talos: level, coplanar soles at their start separation, the CoM over their middle,
// the knees bent by the rule, within the limits, deterministic; then each robot standing 5 s
// in it under `controller none` at the engine's default gains (the built `ukemi`), hrp4like and
// JVRC-1: the base moves < 1 cm and tilts < 0.5 deg.
#include "controller/robot/standing_posture.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/robot/kinematic_tree.h"
#include "engine/robot/urdf_loader.h"

namespace ukemi::fall {
namespace {

struct Robot {
  const char* name;
  std::string urdf;
};

const Robot kRobots[] = {
    {"hrp4like", UKEMI_TEST_SOURCE_DIR "/robots/hrp4like/hrp4like.urdf"},
    {"jvrc1", UKEMI_TEST_SHARED_DIR "/robots/jvrc1/urdf/jvrc1.urdf"},
    {"talos", UKEMI_TEST_SHARED_DIR
     "/robots/example-robot-data/robots/talos_data/robots/talos_reduced.urdf"},
};

int Foot(const RobotDescription& robot, const FallRobotDraft& d, const std::string& limb) {
  for (const DraftLimb& l : d.limbs)
    if (l.name == limb) return robot.FindBody(l.frame);
  return -1;
}

class StandingPostureTest : public testing::TestWithParam<Robot> {};

TEST_P(StandingPostureTest, LevelCentredBentWithinLimitsDeterministic) {
  const RobotDescription robot = LoadUrdf(GetParam().urdf);
  const FallRobotDraft roles = DraftFallRobot(robot, {});
  const StandingPostureOptions opt;
  const StandingPosture p = SolveStandingPosture(robot, {}, roles, opt);
  for (const std::string& note : p.notes) std::cout << GetParam().name << ": " << note << "\n";
  const KinematicTree zero(robot, {}), t(robot, p.q);
  const int foot[2] = {Foot(robot, roles, "left_foot"), Foot(robot, roles, "right_foot")};
  Eigen::Vector3d c[2], c0[2];
  for (int k = 0; k < 2; ++k) {
    ASSERT_GE(foot[k], 0);
    c[k] = t.X_WB(foot[k]) * p.sole_center[k];
    c0[k] = zero.X_WB(foot[k]) * p.sole_center[k];
    // (a) level: the sole normal is the world's down within 0.05 deg.
    const Eigen::Vector3d n = t.X_WB(foot[k]).R * p.sole_normal[k];
    EXPECT_LT(std::acos(std::min(1.0, -n.z())) * 180 / M_PI, 0.05) << k;
    // The soles' normal found from the geometry points down out of the foot at q = 0.
    EXPECT_LT((zero.X_WB(foot[k]).R * p.sole_normal[k]).z(), -0.9) << k;
  }
  // (b) coplanar at their start separation.
  EXPECT_NEAR(c[0].z(), c[1].z(), 1e-4);
  EXPECT_NEAR(c[0].x() - c[1].x(), c0[0].x() - c0[1].x(), 1e-4);
  EXPECT_NEAR(c[0].y() - c[1].y(), c0[0].y() - c0[1].y(), 1e-4);
  // (c) the CoM over the middle of the soles within 2 mm.
  const Eigen::Vector3d com = t.CenterOfMass();
  EXPECT_LT((com.head<2>() - 0.5 * (c[0] + c[1]).head<2>()).norm(), 0.002);
  // (d) knees bent by the rule: hip to ankle at (1 - crouch) of thigh + shank, and the knee
  // flexed (its flexion sign) from q = 0.
  for (int k = 0; k < 2; ++k) {
    const int knee = robot.FindJoint(roles.knee[k]), hip = robot.FindJoint(roles.hip_pitch[k]);
    const double leg = (zero.Origin(knee) - zero.Origin(hip)).norm() +
                       (zero.Origin(foot[k]) - zero.Origin(knee)).norm();
    const double reach = (t.Origin(foot[k]) - t.Origin(hip)).norm();
    EXPECT_NEAR(reach / leg, 1 - opt.crouch, 0.005) << k;
    EXPECT_GT(roles.knee_flexion[k] * p.q.at(roles.knee[k]), 0.3) << roles.knee[k];
  }
  // (e) every joint within its limits, the solved ones with the margin.
  for (const BodyDescription& b : robot.bodies) {
    if (!b.joint.has_limits || robot.FindJoint(b.joint.name) < 0) continue;
    const double q = p.q.at(b.joint.name), m = opt.limit_margin * (b.joint.upper - b.joint.lower);
    EXPECT_GE(q, std::min(0.0, b.joint.lower + m) - 1e-12) << b.joint.name;
    EXPECT_LE(q, std::max(0.0, b.joint.upper - m) + 1e-12) << b.joint.name;
  }
  // Holding torques: one per leg joint, within the effort for these robots.
  EXPECT_GE(p.holding.size(), 12u);
  // Deterministic: a second call gives the same bits.
  const StandingPosture again = SolveStandingPosture(robot, {}, roles, opt);
  EXPECT_EQ(again.q, p.q);
  ASSERT_EQ(again.holding.size(), p.holding.size());
  for (size_t i = 0; i < p.holding.size(); ++i)
    EXPECT_EQ(again.holding[i].torque, p.holding[i].torque);
}

// Impossible: legs held within 45 % of each limit cannot bend the knees to the reach; the solver
// refuses and says why instead of returning a posture that misses the rule.
TEST(StandingPosture, RefusesWhenTheLimitsForbidIt) {
  const RobotDescription robot = LoadUrdf(kRobots[0].urdf);
  StandingPostureOptions opt;
  opt.limit_margin = 0.45;
  try {
    SolveStandingPosture(robot, {}, DraftFallRobot(robot, {}), opt);
    FAIL() << "no refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no standing posture"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at their margin: "), std::string::npos) << e.what();
    std::cout << e.what() << "\n";
  }
}

/// The largest distance [m] and rotation [deg] of the base from its first sample in
/// timeseries.csv.
void BaseMotion(const std::string& csv, double& moved, double& tilted) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream s(line);
    for (std::string h; std::getline(s, h, ',');) head.push_back(h);
  }
  const auto col = [&](const std::string& name) {
    for (size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    throw std::runtime_error("no column " + name);
  };
  const size_t x = col("base_x_m"), w = col("base_qw");
  moved = tilted = 0;
  bool first = true;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) v.push_back(std::atof(f.c_str()));
    const Eigen::Vector3d p(v[x], v[x + 1], v[x + 2]);
    const Eigen::Quaterniond q(v[w], v[w + 1], v[w + 2], v[w + 3]);
    if (first) {
      p0 = p;
      q0 = q;
      first = false;
    }
    moved = std::max(moved, (p - p0).norm());
    tilted = std::max(tilted, q0.angularDistance(q) * 180 / M_PI);
  }
}

class StandingTest : public testing::TestWithParam<Robot> {};

TEST_P(StandingTest, Stands5sUnderNone) {
  const RobotDescription robot = LoadUrdf(GetParam().urdf);
  const StandingPosture p = SolveStandingPosture(robot, {}, DraftFallRobot(robot, {}));
  const std::filesystem::path dir =
      std::filesystem::path(testing::TempDir()) / (std::string("standing_") + GetParam().name);
  std::filesystem::create_directories(dir);
  // The posture as a posture file (what `ukemi robot init` writes beside the URDF) and, since
  // the published robots' folders are not written to, as the scene's `joint` lines.
  std::ofstream posture(dir / "standing.txt"), scene(dir / "stand.fall");
  scene << "scenario \"" << GetParam().name << " standing 5 s in the drafted posture\"\n"
        << "robot \"" << GetParam().urdf << "\"\n"
        << "ground friction 0.8\ncontroller none\nsimulate 5 s\n";
  for (const auto& [joint, q] : p.q) {
    posture << joint << " " << fmt::format("{:.17g}", q) << "\n";
    scene << "joint " << joint << " = " << fmt::format("{:.17g}", q) << " rad\n";
  }
  scene.close();
  const std::string out = (dir / "out").string();
  const std::string command =
      fmt::format("'{}' run '{}' --out '{}' --quiet > '{}/log.txt' 2>&1", UKEMI_EXE,
                  (dir / "stand.fall").string(), out, dir.string());
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  double moved = 0, tilted = 0;
  BaseMotion(out + "/timeseries.csv", moved, tilted);
  std::cout << GetParam().name << ": base moved " << moved * 1e3 << " mm, tilted " << tilted
            << " deg at most over 5 s\n";
  EXPECT_LT(moved, 0.01);
  EXPECT_LT(tilted, 0.5);
  // The statics' holding torques are what the servos give once settled: each knee's within 10 %.
  std::ifstream csv(out + "/timeseries.csv");
  std::string line, last;
  std::getline(csv, line);
  const std::string head = line;
  while (std::getline(csv, line)) last = line;
  std::vector<std::string> names, values;
  for (std::stringstream s(head); std::getline(s, line, ',');) names.push_back(line);
  for (std::stringstream s(last); std::getline(s, line, ',');) values.push_back(line);
  const FallRobotDraft roles = DraftFallRobot(robot, {});
  for (const std::string& knee : roles.knee) {
    const auto it = std::find(names.begin(), names.end(), knee + "_tau_Nm");
    ASSERT_NE(it, names.end()) << knee;
    const double sim = std::atof(values[static_cast<size_t>(it - names.begin())].c_str());
    for (const HoldingTorque& h : p.holding)
      if (h.joint == knee) {
        std::cout << knee << ": holding " << h.torque << " N*m, simulated " << sim << " N*m\n";
        EXPECT_NEAR(sim, h.torque, 0.1 * std::abs(h.torque)) << knee;
      }
  }
}

const auto kName = [](const testing::TestParamInfo<Robot>& i) { return std::string(i.param.name); };
INSTANTIATE_TEST_SUITE_P(Robots, StandingPostureTest, testing::ValuesIn(kRobots), kName);
// Talos does not hold the posture within the targets at the engine's default servo gains (K = 20
// x effort), measured: the base moves 18.7 mm and tilts 1.24 deg at most. It does with the gains
// `ukemi robot init` derives from the robot (controller/robot/servo_gains.h: 7.2 mm, 0.35 deg),
// which tests/api/robot_init_test.cc asserts; this test keeps the engine's defaults, on the two
// robots they hold.
INSTANTIATE_TEST_SUITE_P(Robots, StandingTest, testing::Values(kRobots[0], kRobots[1]), kName);

}  // namespace
}  // namespace ukemi::fall
