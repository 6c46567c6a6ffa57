// `ukemi run --plots` and `ukemi compare --plots` (docs/plots.md, docs/outputs.md): the built
// binary writes the documented PNG files, each a valid PNG of 800 × 600 with no temporary file
// left; the compare table has its rows; and, on hand-built recordings, the knee stop of the
// table and the `adaptive` plots (a strategy the binary may not have yet).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "plot/run_plots.h"
#include "report/compare_table.h"
#include "tests/common/process_output.h"
#include "tests/common/report_fixtures.h"
#include "tests/plot/png_check.h"

namespace ukemi {
namespace {
namespace fs = std::filesystem;

using test::ShellQuote;

const std::vector<std::string> kPitchJoints = {
    "L_HIP_P", "L_KNEE_P", "L_ANKLE_P", "L_SHOULDER_P", "L_ELBOW_P",
    "R_HIP_P", "R_KNEE_P", "R_ANKLE_P", "R_SHOULDER_P", "R_ELBOW_P"};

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
  for (const std::string& j : kPitchJoints) {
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
  for (const char* row : {"IMU peak ", "IMU peak z", "knee stop hit", "joint limit hits",
                          "max torque ratio", "first impact", "rest time", "passed", "plots: "})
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

TEST_F(PlotsCliTest, AdaptiveGetsKBTauOfTheRightLegPitchJointsItHas) {
  // No R_ANKLE_P: two series per plot; the knee comes from R_KNEE_P.
  const std::vector<std::string> joints = {"L_KNEE_P", "R_HIP_P", "R_KNEE_P"};
  const Recording stiff = RecordingWith(joints), adaptive = RecordingWith(joints);
  const RobotDescription robot = RobotWith(joints);
  EXPECT_EQ(KneeJoint(stiff), std::optional<size_t>(2));
  const std::vector<std::string> files = WriteComparePlots(
      dir_.string(), {{"stiff", &stiff, &robot}, {"adaptive", &adaptive, &robot}});
  EXPECT_EQ(files,
            (std::vector<std::string>{"plot_knee.png", "plot_imu_z.png", "plot_adaptive_K.png",
                                      "plot_adaptive_B.png", "plot_adaptive_tau.png"}));
  for (const std::string& f : files) ExpectPng(dir_ / f);
  ExpectNoTemporaryFiles(dir_);
}

TEST_F(PlotsCliTest, RobotWithoutKneeOrPitchNamesStillGetsPlots) {
  const std::vector<std::string> joints = {"joint1", "joint2"};
  const Recording rec = RecordingWith(joints);
  const RobotDescription robot = RobotWith(joints);
  EXPECT_FALSE(KneeJoint(rec).has_value());
  // No pitch-joint name: every joint is plotted.
  EXPECT_EQ(PlottedJoints(rec), (std::vector<size_t>{0, 1}));
  const std::vector<std::string> run = WriteRunPlots(dir_.string(), rec, robot);
  EXPECT_EQ(run, (std::vector<std::string>{"plot_imu.png", "plot_com_speed.png",
                                           "plot_q_joint1.png", "plot_tau_joint1.png",
                                           "plot_q_joint2.png", "plot_tau_joint2.png", "plot_K.png",
                                           "plot_B.png", "plot_KB.png"}));
  EXPECT_EQ(WriteComparePlots(dir_.string(), {{"zero", &rec, &robot}}),
            (std::vector<std::string>{"plot_imu_z.png"}));
  EXPECT_EQ(KneeStopOf(rec).knee, false);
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
  const std::vector<std::string> run = WriteRunPlots(dir_.string(), rec, robot);
  const std::vector<std::string> preview(run.end() - 6, run.end());
  EXPECT_EQ(preview, (std::vector<std::string>{"plot_momentum_x.png", "plot_momentum_y.png",
                                               "plot_momentum_z.png", "plot_gravity_x.png",
                                               "plot_gravity_y.png", "plot_gravity_z.png"}));
  for (const std::string& f : preview) ExpectPng(dir_ / f);
  ExpectNoTemporaryFiles(dir_);
}

TEST(CompareTable, KneeStopHitIsTheFirstStopOfAKneeJoint) {
  Recording rec = RecordingWith({"R_HIP_P", "R_KNEE_P", "L_KNEE_P"});
  EXPECT_TRUE(KneeStopOf(rec).knee);
  EXPECT_FALSE(KneeStopOf(rec).hit.has_value());
  rec.stop_hits = {{"R_HIP_P", 0.40, 0.01, false},
                   {"L_KNEE_P", 0.52, 0.01, true},
                   {"R_KNEE_P", 0.48, 0.02, true}};
  const KneeStop k = KneeStopOf(rec);
  ASSERT_TRUE(k.hit.has_value());
  EXPECT_EQ(k.hit->joint, "R_KNEE_P");
  EXPECT_DOUBLE_EQ(k.hit->time_s, 0.48);

  CompareEntry a{testing::MakeReport(), "out/zero"}, b{testing::MakeReport(), "out/stiff"};
  a.report.strategy = "zero";
  b.report.strategy = "stiff";
  const std::string table = FormatStrategyTable({a, b}, {k, KneeStop{true, std::nullopt}});
  EXPECT_NE(table.find("knee stop hit     yes at 0.48 s  no\n"), std::string::npos) << table;
  EXPECT_NE(table.find("IMU peak z"), std::string::npos) << table;
}

}  // namespace
}  // namespace ukemi
