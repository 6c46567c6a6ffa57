// `ukemi run --plots` and `ukemi compare --plots` (docs/plots.md, docs/outputs.md): the built
// binary writes the documented PNG files, each a valid PNG of 800 × 600 with no temporary file
// left; the compare table has its rows; and, on hand-built recordings, the knee stop of the
// table and the `adaptive` plots (a strategy the binary may not have yet).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "plot/run_plots.h"
#include "report/compare_report.h"
#include "report/compare_table.h"
#include "tests/common/process_output.h"
#include "tests/common/report_fixtures.h"
#include "tests/plot/png_check.h"

namespace ukemi {
namespace {
namespace fs = std::filesystem;

using test::ShellQuote;

/// hrp4like's joints with a role in its fall_controller.txt (docs/outputs.md "Plotted joints").
const std::vector<std::string> kRoleJoints = [] {
  std::vector<std::string> joints;
  for (const char* side : {"L_", "R_"})
    for (const char* j : {"HIP_P", "KNEE_P", "ANKLE_P", "ANKLE_R", "SHOULDER_P", "SHOULDER_R",
                          "SHOULDER_Y", "ELBOW_P", "WRIST_Y", "WRIST_P", "WRIST_R"})
      joints.push_back(side + std::string(j));
  return joints;
}();

class PlotsCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / "ukemi_plots_cli" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  test::ProcessResult Ukemi(const std::vector<std::string>& args) const {
    std::string command = ShellQuote(UKEMI_EXE);
    for (const std::string& a : args) command += " " + ShellQuote(a);
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    command += " >" + ShellQuote(out.string()) + " 2>" + ShellQuote(err.string()) + " </dev/null";
    const int status = std::system(command.c_str());
    test::ProcessResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = test::ReadWholeFile(out);
    r.err = test::ReadWholeFile(err);
    return r;
  }

  /// scenes/drop_1m.fall without its expectations (they ask for more than the short runs
  /// here simulate), in the test's folder, its `include` made absolute.
  std::string DropScene() const {
    const fs::path scenes = fs::path(UKEMI_TEST_SOURCE_DIR) / "scenes";
    std::stringstream in(test::ReadWholeFile(scenes / "drop_1m.fall"));
    std::string text;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("expect", 0) == 0) continue;
      const size_t quote = line.find('"');
      if (line.rfind("include", 0) == 0 && quote != std::string::npos && line[quote + 1] != '/')
        line.insert(quote + 1, scenes.string() + "/");
      text += line + "\n";
    }
    const fs::path path = dir_ / "drop.fall";
    std::ofstream(path) << text;
    return path.string();
  }

  /// The PNG files of `dir` (names).
  static std::set<std::string> Pngs(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".png") names.insert(e.path().filename().string());
    return names;
  }

  /// Every file of `dir` is complete: no NAME.tmp.<pid> left.
  static void ExpectNoTemporaryFiles(const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }

  static void ExpectPng(const fs::path& path) {
    const test::PngInfo png = test::CheckPngFile(path);
    EXPECT_TRUE(png.valid) << path << ": " << png.error;
    EXPECT_EQ(png.width, 800u) << path;
    EXPECT_EQ(png.height, 600u) << path;
  }

  fs::path dir_;
};

TEST_F(PlotsCliTest, RunPlotsWritesTheStandardSet) {
  const fs::path out = dir_ / "run";
  const test::ProcessResult r = Ukemi(
      {"run", DropScene(), "--set", "duration=0.3s", "--quiet", "--plots", "--out", out.string()});
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.code << r.out << r.err;
  std::set<std::string> expected = {"plot_imu.png", "plot_com_speed.png", "plot_K.png",
                                    "plot_B.png", "plot_KB.png"};
  for (const std::string& j : kRoleJoints) {
    expected.insert("plot_q_" + j + ".png");
    expected.insert("plot_tau_" + j + ".png");
  }
  EXPECT_EQ(Pngs(out), expected);
  for (const std::string& name : expected) ExpectPng(out / name);
  ExpectNoTemporaryFiles(out);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST_F(PlotsCliTest, RunWithoutPlotsWritesNoPlot) {
  const fs::path out = dir_ / "run";
  const test::ProcessResult r =
      Ukemi({"run", DropScene(), "--set", "duration=0.05s", "--quiet", "--out", out.string()});
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.code << r.out << r.err;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(Pngs(out).empty());
}

TEST_F(PlotsCliTest, CompareTwoStrategiesWritesTheOverlays) {
  const fs::path out = dir_ / "cmp";
  const test::ProcessResult r =
      Ukemi({"compare", DropScene(), "--strategies", "none,stiff", "--set", "duration=0.3s",
             "--jobs", "2", "--plots", "--out", out.string()});
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.code << r.out << r.err;
  // No strategy is named adaptive: only the two overlays.
  EXPECT_EQ(Pngs(out), (std::set<std::string>{"plot_knee.png", "plot_imu_z.png"}));
  ExpectPng(out / "plot_knee.png");
  ExpectPng(out / "plot_imu_z.png");
  for (const char* strategy : {"none", "stiff"}) {
    ExpectPng(out / strategy / "plot_imu.png");
    ExpectPng(out / strategy / "plot_q_R_KNEE_P.png");
  }
  ExpectNoTemporaryFiles(out);
  for (const char* row :
       {"fall detected", "IMU peak ", "IMU peak z", "knee stop hit", "joint limit hits",
        "max torque ratio", "first impact", "least singularity angle", "rest time", "QP solves",
        "QP failures", "QP relaxed", "passed", "plots: "})
    EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
}

TEST_F(PlotsCliTest, CompareWithoutPlotsWritesNoPlot) {
  const fs::path out = dir_ / "cmp";
  const test::ProcessResult r = Ukemi({"compare", DropScene(), "--strategies", "stiff", "--set",
                                       "duration=0.05s", "--out", out.string()});
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.code << r.out << r.err;
  EXPECT_TRUE(Pngs(out).empty());
  EXPECT_TRUE(Pngs(out / "stiff").empty());
}

/// A robot description with one revolute joint per name (limits [-0.1, 2.5] rad).
RobotDescription RobotWith(const std::vector<std::string>& joints) {
  RobotDescription robot;
  robot.bodies.emplace_back();
  robot.bodies.back().name = "BODY";
  for (const std::string& name : joints) {
    BodyDescription b;
    b.name = name + "_LINK";
    b.parent = 0;
    b.joint.name = name;
    b.joint.type = JointType::kRevolute;
    b.joint.has_limits = true;
    b.joint.lower = -0.1;
    b.joint.upper = 2.5;
    b.joint.effort = 100;
    robot.bodies.push_back(b);
  }
  return robot;
}

/// testing::MakeRecording with the joints renamed to `joints` (its rows widened as needed).
Recording RecordingWith(const std::vector<std::string>& joints, size_t n = 101) {
  Recording r = testing::MakeRecording(n);
  const size_t nj = joints.size();
  r.joint_names = joints;
  r.joint_effort.assign(nj, 100.0);
  for (auto* series : {&r.q, &r.qd, &r.tau, &r.K, &r.B}) series->assign(n * nj, 0.0);
  for (size_t s = 0; s < n; ++s)
    for (size_t j = 0; j < nj; ++j) {
      r.q[s * nj + j] = 0.5 + 0.01 * static_cast<double>(j);
      r.K[s * nj + j] = 1000.0 - static_cast<double>(s);
      r.B[s * nj + j] = 10.0;
      r.tau[s * nj + j] = 5.0 * static_cast<double>(j);
    }
  return r;
}

/// Roles as a fall-controller file would give them (JointRolesOf is tested on the robots).
JointRoles RolesWith(const std::vector<std::string>& plotted, const std::string& right_knee,
                     const std::vector<std::string>& leg) {
  JointRoles roles;
  roles.file = "fall_controller.txt";
  roles.plotted = plotted;
  roles.knee[1] = right_knee;
  roles.leg = leg;
  return roles;
}

TEST_F(PlotsCliTest, AdaptiveGetsKBTauOfTheRightLegOfItsRoles) {
  // Names that say nothing: the roles alone pick the knee and the leg.
  const std::vector<std::string> joints = {"a", "b", "c", "d"};
  const Recording stiff = RecordingWith(joints), adaptive = RecordingWith(joints);
  const RobotDescription robot = RobotWith(joints);
  const JointRoles roles = RolesWith({"b", "c"}, "c", {"b", "c"});
  EXPECT_EQ(KneeJoint(stiff, roles), std::optional<size_t>(2));
  EXPECT_EQ(PlottedJoints(stiff, roles), (std::vector<size_t>{1, 2}));
  const std::vector<std::string> files = WriteComparePlots(
      dir_.string(), {{"stiff", &stiff, &robot, &roles}, {"adaptive", &adaptive, &robot, &roles}});
  EXPECT_EQ(files,
            (std::vector<std::string>{"plot_knee.png", "plot_imu_z.png", "plot_adaptive_K.png",
                                      "plot_adaptive_B.png", "plot_adaptive_tau.png"}));
  for (const std::string& f : files) ExpectPng(dir_ / f);
  ExpectNoTemporaryFiles(dir_);
  const std::vector<std::string> run = WriteRunPlots(dir_.string(), stiff, robot, roles);
  EXPECT_EQ(run, (std::vector<std::string>{"plot_imu.png", "plot_com_speed.png", "plot_q_b.png",
                                           "plot_tau_b.png", "plot_q_c.png", "plot_tau_c.png",
                                           "plot_K.png", "plot_B.png", "plot_KB.png"}));
}

TEST_F(PlotsCliTest, NamesAloneGiveNoRole) {
  // The old rule read roles from names (R_KNEE_P, *HIP_P*): without roles, none is guessed.
  const std::vector<std::string> joints = {"R_HIP_P", "R_KNEE_P", "R_ANKLE_P"};
  const Recording rec = RecordingWith(joints);
  EXPECT_FALSE(KneeJoint(rec, JointRoles{}).has_value());
  EXPECT_FALSE(KneeStopOf(rec, JointRoles{}).knee);
}

TEST_F(PlotsCliTest, WithoutRolesTheJointsThatMovedMostArePlotted) {
  // 14 joints, joint j swinging by j * 0.01 rad except joint 3, which does not move: the 12
  // that moved most are all but joints 0 and 3, in recording order.
  std::vector<std::string> joints;
  for (int j = 0; j < 14; ++j) joints.push_back("j" + std::to_string(j));
  Recording rec = RecordingWith(joints);
  const size_t nj = joints.size();
  for (size_t s = 0; s < rec.num_samples(); ++s)
    for (size_t j = 0; j < nj; ++j)
      rec.q[s * nj + j] = j == 3 ? 0.0 : 0.01 * static_cast<double>(j) * std::sin(0.1 * s);
  std::vector<size_t> expected;
  for (size_t j = 0; j < nj; ++j)
    if (j != 0 && j != 3) expected.push_back(j);
  EXPECT_EQ(PlottedJoints(rec, JointRoles{}), expected);
  EXPECT_EQ(LargestExcursionJoints(rec, 2), (std::vector<size_t>{12, 13}));
  // A sample that is not a number is no position: joint "held" (nan, then 0.5 throughout)
  // has not moved; joint "swing" has, by 0.2 rad.
  Recording two = RecordingWith({"held", "swing"});
  for (size_t k = 0; k < two.num_samples(); ++k) {
    two.q[2 * k] = k == 0 ? std::nan("") : 0.5;
    two.q[2 * k + 1] = k % 2 ? 0.1 : -0.1;
  }
  EXPECT_EQ(LargestExcursionJoints(two, 1), (std::vector<size_t>{1}));
}

TEST_F(PlotsCliTest, RobotWithoutRolesStillGetsPlots) {
  const std::vector<std::string> joints = {"joint1", "joint2"};
  Recording rec = RecordingWith(joints);
  for (size_t s = 0; s < rec.num_samples(); ++s) rec.q[s * 2 + 1] = 0.001 * static_cast<double>(s);
  const RobotDescription robot = RobotWith(joints);
  EXPECT_FALSE(KneeJoint(rec, JointRoles{}).has_value());
  // Two joints: both are plotted.
  EXPECT_EQ(PlottedJoints(rec, JointRoles{}), (std::vector<size_t>{0, 1}));
  const std::vector<std::string> run = WriteRunPlots(dir_.string(), rec, robot, JointRoles{});
  EXPECT_EQ(run, (std::vector<std::string>{"plot_imu.png", "plot_com_speed.png",
                                           "plot_q_joint1.png", "plot_tau_joint1.png",
                                           "plot_q_joint2.png", "plot_tau_joint2.png", "plot_K.png",
                                           "plot_B.png", "plot_KB.png"}));
  // No knee known: the joint that moved most (joint2) stands in for the knee plot.
  EXPECT_EQ(WriteComparePlots(dir_.string(), {{"zero", &rec, &robot, nullptr}}),
            (std::vector<std::string>{"plot_knee.png", "plot_imu_z.png"}));
  EXPECT_EQ(KneeStopOf(rec, JointRoles{}).knee, false);
}

TEST_F(PlotsCliTest, PreviewSeriesGetTheMomentumAndGravityPlots) {
  // adaptive_mpc's controller series (Fig. 4.4–4.5): six more plots, only when they exist.
  const std::vector<std::string> joints = {"joint1"};
  Recording rec = RecordingWith(joints);
  const RobotDescription robot = RobotWith(joints);
  ControllerLog& log = rec.controller;
  for (const char* what : {"momentum_", "gravity_"}) {
    for (const char* axis : {"x", "y", "z"}) log.series_names.push_back(what + std::string(axis));
    for (const char* limb : {"left_hand", "right_hand", "left_foot", "right_foot"})
      for (const char* axis : {"x", "y", "z"})
        log.series_names.push_back(what + std::string(limb) + "_" + axis);
  }
  for (int tick = 0; tick < 100; ++tick) {
    log.tick_t.push_back(0.005 * tick);
    for (size_t k = 0; k < log.series_names.size(); ++k)
      log.values.push_back(tick < 10 ? std::nan("") : 10.0 - 0.1 * tick + static_cast<double>(k));
  }
  const std::vector<std::string> run = WriteRunPlots(dir_.string(), rec, robot, JointRoles{});
  const std::vector<std::string> preview(run.end() - 6, run.end());
  EXPECT_EQ(preview, (std::vector<std::string>{"plot_momentum_x.png", "plot_momentum_y.png",
                                               "plot_momentum_z.png", "plot_gravity_x.png",
                                               "plot_gravity_y.png", "plot_gravity_z.png"}));
  for (const std::string& f : preview) ExpectPng(dir_ / f);
  ExpectNoTemporaryFiles(dir_);
}

/// The cells of the table's row `label` (cells are separated by two or more blanks).
std::vector<std::string> Row(const std::string& table, const std::string& label) {
  std::stringstream in(table);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    size_t i = line.find_first_not_of(' ');
    while (i != std::string::npos && i < line.size()) {
      size_t end = line.find("  ", i);
      cells.push_back(line.substr(i, end == std::string::npos ? end : end - i));
      i = end == std::string::npos ? end : line.find_first_not_of(' ', end);
    }
    if (!cells.empty() && cells.front() == label) return {cells.begin() + 1, cells.end()};
  }
  return {};
}

TEST(CompareTable, KneeStopHitIsTheFirstStopOfAKneeOfTheRoles) {
  Recording rec = RecordingWith({"hip", "kr", "kl"});
  JointRoles roles = RolesWith({"hip", "kr", "kl"}, "kr", {"hip", "kr"});
  roles.knee[0] = "kl";
  EXPECT_TRUE(KneeStopOf(rec, roles).knee);
  EXPECT_FALSE(KneeStopOf(rec, roles).hit.has_value());
  rec.stop_hits = {{"hip", 0.40, 0.01, false}, {"kl", 0.52, 0.01, true}, {"kr", 0.48, 0.02, true}};
  const KneeStop k = KneeStopOf(rec, roles);
  ASSERT_TRUE(k.hit.has_value());
  EXPECT_EQ(k.hit->joint, "kr");
  EXPECT_DOUBLE_EQ(k.hit->time_s, 0.48);

  CompareEntry a{testing::MakeReport(), "out/zero"}, b{testing::MakeReport(), "out/stiff"};
  a.report.strategy = "zero";
  b.report.strategy = "stiff";
  const std::string table = FormatStrategyTable({a, b}, {k, KneeStop{true, std::nullopt}});
  EXPECT_EQ(Row(table, "knee stop hit"), (std::vector<std::string>{"yes at 0.48 s", "no"}))
      << table;
  EXPECT_NE(table.find("IMU peak z"), std::string::npos) << table;
}

TEST(CompareTable, NewRowsInTheTableAndInCompareJson) {
  CompareEntry a{testing::MakeReport(), "out/none"}, b{testing::MakeReport(), "out/stiff"};
  a.report.strategy = "none";
  b.report.strategy = "stiff";
  Metrics& m = b.report.metrics;
  m.fall_detected_s = 0.565;
  m.min_singularity_angle_deg = 12.5;
  m.qp_backend = "goldfarb_idnani";
  m.qp_solves = 321;
  m.qp_failures = 4;
  m.qp_relaxed = 7;
  a.report.metrics.fall_detected_s.reset();
  a.report.metrics.min_singularity_angle_deg.reset();
  a.report.metrics.qp_backend.clear();
  a.report.metrics.qp_solves = a.report.metrics.qp_failures = 0;
  const std::string table = FormatStrategyTable({a, b}, {});
  using Cells = std::vector<std::string>;
  EXPECT_EQ(Row(table, "fall detected"), (Cells{"no", "yes at 0.565 s"})) << table;
  EXPECT_EQ(Row(table, "least singularity angle"), (Cells{"-", "12.5 deg"})) << table;
  EXPECT_EQ(Row(table, "QP solves"), (Cells{"-", "321"})) << table;
  EXPECT_EQ(Row(table, "QP failures"), (Cells{"-", "4"})) << table;
  EXPECT_EQ(Row(table, "QP relaxed"), (Cells{"-", "7"})) << table;
  const nlohmann::ordered_json j = CompareJson({a, b}, {KneeStop{}, KneeStop{true, std::nullopt}});
  ASSERT_EQ(j["runs"].size(), 2u);
  const nlohmann::ordered_json& t = j["runs"][1]["table"];
  EXPECT_EQ(t["fall detected"], "yes at 0.565 s");
  EXPECT_EQ(t["least singularity angle"], "12.5 deg");
  EXPECT_EQ(t["QP solves"], "321");
  EXPECT_EQ(t["QP failures"], "4");
  EXPECT_EQ(t["QP relaxed"], "7");
  EXPECT_EQ(t["knee stop hit"], "no");
  EXPECT_EQ(j["runs"][0]["table"]["knee stop hit"], "-");
  EXPECT_EQ(j["runs"][0]["table"]["fall detected"], "no");
  // The table's rows in its order.
  std::vector<std::string> keys;
  for (const auto& [key, value] : t.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"fall detected", "IMU peak", "IMU peak z",
                                            "knee stop hit", "joint limit hits", "max torque ratio",
                                            "max excursion", "K chatter", "first impact",
                                            "least singularity angle", "rest time", "QP solves",
                                            "QP failures", "QP relaxed", "passed"}));
}

}  // namespace
}  // namespace ukemi
