// `ukemi robot init` (ukemi/robot_init.h, docs/robots.md "Bring your own robot") on the three
// robots here, each as published: the files it writes run unedited. stand.fall holds 5 s under
// `none` with the base moving < 1 cm and tilting < 0.5 deg; the front, back and side falls pass
// their own expectations under `stiff` (fall detected, first contact on the landing limbs'
// chains, no joint stop where that holds yet). Also: nothing is written over existing files,
// --force replaces them, a refused robot is an input error with the reason.
#include "ukemi/robot_init.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "ukemi/data_dirs.h"
#include "ukemi/loaded_scene.h"
#include "ukemi/simulate.h"

namespace ukemi {
namespace {

namespace fs = std::filesystem;

struct Robot {
  const char* name;
  std::string urdf;
};

const Robot kRobots[] = {
    {"hrp4like", UKEMI_SOURCE_DIR "/robots/hrp4like/hrp4like.urdf"},
    {"jvrc1", UKEMI_SHARED_DIR "/robots/jvrc1/urdf/jvrc1.urdf"},
    {"talos",
     UKEMI_SHARED_DIR "/robots/example-robot-data/robots/talos_data/robots/talos_reduced.urdf"},
};

void PrintTo(const Robot& r, std::ostream* os) { *os << r.name; }

/// A folder of this process's own under the test temp dir.
fs::path FreshDir(const std::string& name) {
  const fs::path dir =
      fs::path(testing::TempDir()) / ("robot_init_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

RobotInitResult Init(const Robot& robot, const fs::path& out, bool force = false) {
  RobotInitOptions o;
  o.urdf = robot.urdf;
  o.out_dir = out.string();
  o.force = force;
  o.search_dirs = StandardRobotDirs();
  return InitRobot(o);
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The base's largest displacement [m] and rotation [deg] from its first sample.
std::pair<double, double> BaseMotion(const Recording& rec) {
  double moved = 0, tilted = 0;
  for (const Pose& X : rec.base) {
    moved = std::max(moved, (X.p - rec.base.front().p).norm());
    tilted = std::max(tilted,
                      Eigen::AngleAxisd(rec.base.front().R.transpose() * X.R).angle() * 180 / M_PI);
  }
  return {moved, tilted};
}

class RobotInitTest : public testing::TestWithParam<Robot> {
 protected:
  void SetUp() override {
    dir_ = FreshDir(GetParam().name);
    const RobotInitResult r = Init(GetParam(), dir_);
    ASSERT_EQ(r.code, ExitCode::kOk) << r.error;
    for (const std::string& n : r.notes) std::cout << GetParam().name << ": " << n << "\n";
    ASSERT_EQ(r.files.size(), 7u);
  }
  RunResult Run(const std::string& scene, const std::string& strategy = "") {
    LoadOptions load;
    if (!strategy.empty()) load.strategy = strategy;
    const RunResult r = Simulate(LoadScene((dir_ / scene).string(), load));
    std::cout << r.messages;
    for (const ExpectationResult& e : r.report.expectations)
      std::cout << GetParam().name << " " << scene << ": " << e.text << ": "
                << (e.passed ? "passed" : "FAILED") << " (" << e.detail << ")\n";
    return r;
  }
  fs::path dir_;
};

TEST_P(RobotInitTest, Stands5sUnderNone) {
  const RunResult r = Run("stand.fall");
  EXPECT_EQ(r.code, ExitCode::kOk) << r.messages;
  ASSERT_FALSE(r.recording.base.empty());
  const auto [moved, tilted] = BaseMotion(r.recording);
  std::cout << GetParam().name << ": base moved " << 1e3 * moved << " mm, tilted " << tilted
            << " deg at most over 5 s\n";
  EXPECT_LT(moved, 0.01);
  EXPECT_LT(tilted, 0.5);
}

// Fall detected and the first contact on the landing limbs' chains, in each direction, and no
// joint stop (robot init's scenes brake before the limits, `limits brake on`). The stops still
// open (issue "Safe falls on every humanoid": JVRC-1's side fall, Talos's three, after the
// impact) are printed, not asserted.
bool StopsStillOpen(const std::string& robot, const std::string& scene) {
  return robot == "talos" || (robot == "jvrc1" && scene == "side_fall.fall");
}

TEST_P(RobotInitTest, FallsForwardBackwardSidewaysUnderStiff) {
  for (const char* scene : {"front_fall.fall", "back_fall.fall", "side_fall.fall"}) {
    const RunResult r = Run(scene);
    ASSERT_TRUE(r.simulated) << scene << "\n" << r.messages;
    EXPECT_TRUE(r.report.complete) << scene;
    int checked = 0;
    for (const ExpectationResult& e : r.report.expectations) {
      if (e.kind == ExpectationKind::kNoJointLimitHit && StopsStillOpen(GetParam().name, scene))
        continue;
      ++checked;
      EXPECT_TRUE(e.passed) << scene << ": " << e.text << ": " << e.detail;
    }
    EXPECT_EQ(checked, StopsStillOpen(GetParam().name, scene) ? 2 : 3) << scene;
  }
}

const auto kName = [](const testing::TestParamInfo<Robot>& i) { return std::string(i.param.name); };
INSTANTIATE_TEST_SUITE_P(Robots, RobotInitTest, testing::ValuesIn(kRobots), kName);

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Two robots this repository has never seen, made from hrp4like's URDF (without its
// rotor_inertia.txt: no armature at all): one with no wrist joints (the hands welded to the
// forearms), one whose elbows are bent 90 deg at q = 0 and straight at q = pi/2. The draft finds
// the elbows and their straight q from the geometry, the posture stands, the front fall is
// detected and lands on the hands' and knees' chains.
TEST(RobotInit, RobotsItHasNeverSeen) {
  const std::string hrp4like = Read(kRobots[0].urdf);
  std::string no_wrist = hrp4like;
  for (const char* side : {"L", "R"})
    for (const char* axis : {"Y", "P", "R"})
      no_wrist = Replaced(
          no_wrist,
          std::string("<joint name=\"") + side + "_WRIST_" + axis + "\" type=\"revolute\">",
          std::string("<joint name=\"") + side + "_WRIST_" + axis + "\" type=\"fixed\">");
  std::string bent = hrp4like;
  for (const std::string side : {"L", "R"})
    bent = Replaced(bent,
                    "<child link=\"" + side +
                        "_forearm\"/>\n    <origin xyz=\"0 0 -0.283\" rpy=\"0 0 0\"/>\n    <axis "
                        "xyz=\"0 1 0\"/>\n    <limit lower=\"-2.14675498\" upper=\"0.034906585\"",
                    "<child link=\"" + side +
                        "_forearm\"/>\n    <origin xyz=\"0 0 -0.283\" rpy=\"0 -1.5707963 0\"/>\n"
                        "    <axis xyz=\"0 1 0\"/>\n    <limit lower=\"-0.57595865\" "
                        "upper=\"1.605702912\"");
  struct Variant {
    const char* name;
    std::string urdf;
    const char* elbow;  ///< The drafted elbow line.
    size_t hand_chain;
  };
  const Variant variants[] = {
      {"nowrist", no_wrist, "elbow left L_ELBOW_P flexes -\n", 2},
      {"bent", bent, "elbow left L_ELBOW_P flexes - straight 1.569\n", 3},
  };
  for (const Variant& v : variants) {
    const fs::path dir = FreshDir(v.name);
    std::ofstream(dir / "robot.urdf") << v.urdf;
    RobotInitOptions o;
    o.urdf = (dir / "robot.urdf").string();
    o.out_dir = (dir / "files").string();
    const RobotInitResult r = InitRobot(o);
    ASSERT_EQ(r.code, ExitCode::kOk) << v.name << ": " << r.error;
    const std::string text = Read(dir / "files/fall_controller.txt");
    EXPECT_NE(text.find(v.elbow), std::string::npos) << v.name << "\n" << text;
    const size_t limb = text.find("\nlimb left_hand ");
    ASSERT_NE(limb, std::string::npos);
    const std::string line = text.substr(limb + 1, text.find('\n', limb + 1) - limb - 1);
    const std::string chain =
        line.substr(line.find(" chain ") + 7, line.find(" comply") - line.find(" chain ") - 7);
    EXPECT_EQ(static_cast<size_t>(std::count(chain.begin(), chain.end(), ' ') + 1), v.hand_chain)
        << v.name << ": " << line;
    const RunResult stand = Simulate(LoadScene((dir / "files/stand.fall").string()));
    EXPECT_EQ(stand.code, ExitCode::kOk) << v.name << "\n" << stand.messages;
    const auto [moved, tilted] = BaseMotion(stand.recording);
    std::cout << v.name << ": base moved " << 1e3 * moved << " mm, tilted " << tilted << " deg\n";
    EXPECT_LT(moved, 0.01) << v.name;
    EXPECT_LT(tilted, 0.5) << v.name;
    const RunResult fall = Simulate(LoadScene((dir / "files/front_fall.fall").string()));
    ASSERT_TRUE(fall.simulated) << fall.messages;
    for (const ExpectationResult& e : fall.report.expectations) {
      if (e.kind == ExpectationKind::kFallDetectedWithin ||
          e.kind == ExpectationKind::kFirstContactOn) {
        EXPECT_TRUE(e.passed) << v.name << ": " << e.text << ": " << e.detail;
      }
    }
  }
}

// A moving link whose published inertia is impossible (the shoulder and elbow links of one
// vendor's humanoid fail the triangle inequality by a factor of 5): refused with the link and
// the clause that fixes it; with --repair inertia drafted, the repair noted, the scenes say
// `repair inertia` and stand.
TEST(RobotInit, ImpossibleInertiaIsRefusedThenRepaired) {
  const fs::path dir = FreshDir("inertia");
  std::ofstream(dir / "robot.urdf") << Replaced(
      Read(kRobots[0].urdf),
      "<inertia ixx=\"0.0038954\" ixy=\"0\" ixz=\"0\" iyy=\"0.0038954\" iyz=\"0\" "
      "izz=\"0.00049\"/>",
      "<inertia ixx=\"0.0004\" ixy=\"0\" ixz=\"0\" iyy=\"0.0004\" iyz=\"0\" izz=\"0.004\"/>");
  RobotInitOptions o;
  o.urdf = (dir / "robot.urdf").string();
  o.out_dir = (dir / "files").string();
  const RobotInitResult refused = InitRobot(o);
  EXPECT_EQ(refused.code, ExitCode::kInvalidInput);
  EXPECT_NE(refused.error.find("link 'R_forearm'"), std::string::npos) << refused.error;
  EXPECT_NE(refused.error.find("repair inertia"), std::string::npos) << refused.error;
  EXPECT_FALSE(fs::exists(dir / "files"));
  o.repair_inertia = true;
  const RobotInitResult repaired = InitRobot(o);
  ASSERT_EQ(repaired.code, ExitCode::kOk) << repaired.error;
  bool noted = false;
  for (const std::string& n : repaired.notes)
    noted |= n.find("repair inertia: link 'R_forearm'") == 0;
  EXPECT_TRUE(noted);
  EXPECT_NE(Read(dir / "files/robot.fall").find("\" repair inertia\n"), std::string::npos);
  const RunResult stand = Simulate(LoadScene((dir / "files/stand.fall").string()));
  EXPECT_EQ(stand.code, ExitCode::kOk) << stand.messages;
}

TEST(RobotInit, WritesNothingOverExistingFilesUnlessForced) {
  const fs::path dir = FreshDir("existing");
  std::ofstream(dir / "fall_controller.txt") << "# mine\n";
  const RobotInitResult refused = Init(kRobots[0], dir);
  EXPECT_EQ(refused.code, ExitCode::kInvalidInput);
  EXPECT_NE(refused.error.find("--force"), std::string::npos) << refused.error;
  EXPECT_NE(refused.error.find((dir / "fall_controller.txt").string()), std::string::npos);
  EXPECT_TRUE(refused.files.empty());
  EXPECT_EQ(Read(dir / "fall_controller.txt"), "# mine\n");
  EXPECT_FALSE(fs::exists(dir / "stand.fall"));
  const RobotInitResult forced = Init(kRobots[0], dir, true);
  ASSERT_EQ(forced.code, ExitCode::kOk) << forced.error;
  EXPECT_NE(Read(dir / "fall_controller.txt").find("torso torso"), std::string::npos);
  // Nothing but the seven files: no temporaries left.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 7);
}

TEST(RobotInit, TheScenesNameTheRobotByAPathThatResolves) {
  const fs::path dir = FreshDir("paths");
  ASSERT_EQ(Init(kRobots[2], dir).code, ExitCode::kOk);
  const std::string robot = Read(dir / "robot.fall");
  // Talos lies in a search folder (../shared/robots): the short path, not ../../...
  EXPECT_NE(robot.find("robot \"example-robot-data/robots/talos_data/robots/talos_reduced.urdf\" "
                       "posture \"standing.txt\" fall controller \"fall_controller.txt\""),
            std::string::npos)
      << robot;
  EXPECT_NE(robot.find("joint leg_left_4_joint gains K "), std::string::npos) << robot;
  // Deterministic: a second draft writes the same bytes.
  const fs::path again = FreshDir("paths_again");
  ASSERT_EQ(Init(kRobots[2], again).code, ExitCode::kOk);
  for (const char* f : {"fall_controller.txt", "standing.txt", "robot.fall", "front_fall.fall"})
    EXPECT_EQ(Read(dir / f), Read(again / f)) << f;
}

TEST(RobotInit, TheRepositorysTalosFilesAreWhatItWrites) {
  // robots/talos_reduced holds robot init's files for Talos, unedited (its README).
  const fs::path dir = FreshDir("repo_talos");
  ASSERT_EQ(Init(kRobots[2], dir).code, ExitCode::kOk);
  const fs::path repo = fs::path(UKEMI_SOURCE_DIR) / "robots/talos_reduced";
  for (const char* f : {"fall_controller.txt", "standing.txt", "robot.fall"})
    EXPECT_EQ(Read(dir / f), Read(repo / f)) << f << ": rerun `ukemi robot init` (its README)";
}

TEST(RobotInit, AnSrdfElsewhereGivesTheScenesItsArmature) {
  // An SRDF a scene would not find beside the URDF (--srdf): its <rotor_params> become `joint
  // ... armature` lines of robot.fall, so that the scenes carry them.
  const fs::path dir = FreshDir("srdf");
  fs::copy_file(UKEMI_SHARED_DIR "/robots/example-robot-data/robots/talos_data/srdf/talos.srdf",
                dir / "mine.srdf");
  RobotInitOptions o;
  o.urdf = kRobots[2].urdf;
  o.srdf = (dir / "mine.srdf").string();
  o.out_dir = (dir / "files").string();
  o.search_dirs = StandardRobotDirs();
  ASSERT_EQ(InitRobot(o).code, ExitCode::kOk);
  const std::string robot = Read(dir / "files/robot.fall");
  EXPECT_NE(robot.find("joint leg_left_4_joint armature 0.1 kg*m^2\n"), std::string::npos) << robot;
  // The one found beside the URDF gives no such lines: a scene finds it by itself.
  EXPECT_EQ(Read(fs::path(UKEMI_SOURCE_DIR) / "robots/talos_reduced/robot.fall").find(" armature "),
            std::string::npos);
  // A missing SRDF is an input error naming it.
  o.srdf = (dir / "none.srdf").string();
  const RobotInitResult missing = InitRobot(o);
  EXPECT_EQ(missing.code, ExitCode::kInvalidInput);
  EXPECT_NE(missing.error.find("none.srdf"), std::string::npos) << missing.error;
}

TEST(RobotInit, ARefusedRobotIsAnInputErrorWithItsReason) {
  const fs::path dir = FreshDir("refused");
  std::ofstream(dir / "arm.urdf")
      << "<robot name=\"arm\">\n  <link name=\"base\">\n    <inertial><mass value=\"1\"/>"
         "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>"
         "</inertial>\n  </link>\n</robot>\n";
  RobotInitOptions o;
  o.urdf = (dir / "arm.urdf").string();
  const RobotInitResult r = InitRobot(o);
  EXPECT_EQ(r.code, ExitCode::kInvalidInput);
  EXPECT_NE(r.error.find("cannot draft the robot's files"), std::string::npos) << r.error;
  EXPECT_TRUE(r.files.empty());
  EXPECT_FALSE(fs::exists(dir / "fall_controller.txt"));
  // A URDF error keeps its file:line:col.
  std::ofstream(dir / "broken.urdf") << "<robot name=\"b\">\n  <link name=\"a\">\n</robot>\n";
  o.urdf = (dir / "broken.urdf").string();
  const RobotInitResult broken = InitRobot(o);
  EXPECT_EQ(broken.code, ExitCode::kInvalidInput);
  EXPECT_NE(broken.error.find(o.urdf + ":"), std::string::npos) << broken.error;
}

}  // namespace
}  // namespace ukemi
