// Outputs by role (docs/outputs.md "Plotted joints"): the joints the plots and the compare
// table show come from each robot's fall-controller file, never from their names; checked on
// hrp4like and on JVRC-1 (../shared/robots/jvrc1 with robots/jvrc1/fall_controller.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "ukemi/ukemi.h"

namespace ukemi {
namespace {
namespace fs = std::filesystem;

RunResult Checked(const std::string& scene) {
  const RunResult r = Check(LoadScene(UKEMI_SOURCE_DIR "/scenes/" + scene));
  EXPECT_EQ(r.code, ExitCode::kOk) << r.messages;
  return r;
}

/// JVRC-1 standing for 50 ms under `strategy`, no expectations.
const char* const kJvrc1Standing =
    "scenario \"jvrc1 roles\"\nrobot \"jvrc1/urdf/jvrc1.urdf\" posture half_sitting\n"
    "ground friction 0.8\ncontroller stiff\nsimulate 0.05 s\n";

bool Has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(JointRoles, Hrp4likeFromItsFallControllerFile) {
  const RunResult r = Checked("front_fall.fall");
  ASSERT_TRUE(r.roles.known());
  EXPECT_NE(r.roles.file.find("hrp4like/fall_controller.txt"), std::string::npos);
  EXPECT_EQ(r.roles.knee[0], "L_KNEE_P");
  EXPECT_EQ(r.roles.knee[1], "R_KNEE_P");
  EXPECT_EQ(r.roles.leg,
            (std::vector<std::string>{"R_HIP_P", "R_KNEE_P", "R_ANKLE_P", "R_ANKLE_R"}));
  for (const char* j : {"L_ELBOW_P", "R_ELBOW_P", "R_KNEE_P", "L_SHOULDER_P", "R_WRIST_R"})
    EXPECT_TRUE(Has(r.roles.plotted, j)) << j;
  for (const char* j : {"R_HIP_Y", "R_HIP_R", "CHEST_P", "NECK_Y"})
    EXPECT_FALSE(Has(r.roles.plotted, j)) << j;
  EXPECT_EQ(r.roles.plotted.size(), 22u);
}

TEST(JointRoles, Jvrc1FromRobotsJvrc1) {
  const RunResult r = Checked("jvrc1_front_fall.fall");
  ASSERT_TRUE(r.roles.known());
  EXPECT_NE(r.roles.file.find("robots/jvrc1/fall_controller.txt"), std::string::npos);
  // JVRC-1's knees are R_KNEE / L_KNEE: no "KNEE_P" in the name.
  EXPECT_EQ(r.roles.knee[0], "L_KNEE");
  EXPECT_EQ(r.roles.knee[1], "R_KNEE");
  EXPECT_EQ(r.roles.leg, (std::vector<std::string>{"R_HIP_P", "R_HIP_R", "R_HIP_Y", "R_KNEE",
                                                   "R_ANKLE_R", "R_ANKLE_P"}));
  for (const char* j : {"L_ELBOW_P", "R_ELBOW_P", "L_KNEE", "R_KNEE", "R_SHOULDER_P"})
    EXPECT_TRUE(Has(r.roles.plotted, j)) << j;
  for (const char* j : {"R_UTHUMB", "R_LINDEX", "WAIST_R", "NECK_P"})
    EXPECT_FALSE(Has(r.roles.plotted, j)) << j;
}

TEST(JointRoles, Jvrc1PlotsNameItsKneesAndElbows) {
  const RunResult r =
      Simulate(LoadSceneText(kJvrc1Standing, UKEMI_SOURCE_DIR "/scenes/roles.fall"));
  ASSERT_TRUE(r.simulated) << r.messages;
  const fs::path dir = fs::path(::testing::TempDir()) / "ukemi_roles_jvrc1";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const PlotStatus plots = WritePlots(r, dir.string());
  ASSERT_TRUE(plots.ok) << plots.messages;
  const std::set<std::string> files(plots.files.begin(), plots.files.end());
  for (const char* f :
       {"plot_q_R_KNEE.png", "plot_q_L_KNEE.png", "plot_tau_R_KNEE.png", "plot_q_R_ELBOW_P.png",
        "plot_q_L_ELBOW_P.png", "plot_K.png", "plot_B.png", "plot_KB.png"}) {
    EXPECT_TRUE(files.count(f)) << f;
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_FALSE(files.count("plot_q_R_UTHUMB.png"));
  fs::remove_all(dir);
}

TEST(JointRoles, Jvrc1CompareGetsTheKneeAndTheAdaptiveLeg) {
  CompareOptions options;
  options.strategies = {"stiff", "adaptive"};
  options.out_dir = (fs::path(::testing::TempDir()) / "ukemi_roles_jvrc1_compare").string();
  fs::remove_all(options.out_dir);
  const fs::path scene = fs::path(::testing::TempDir()) / "ukemi_roles_jvrc1.fall";
  { std::ofstream(scene) << kJvrc1Standing; }
  const Comparison c = Compare(scene.string(), options);
  ASSERT_EQ(c.runs.size(), 2u);
  for (const RunResult& r : c.runs) ASSERT_TRUE(r.simulated) << r.messages;
  const PlotStatus plots = WriteComparisonPlots(c);
  ASSERT_TRUE(plots.ok) << plots.messages;
  EXPECT_EQ(plots.files,
            (std::vector<std::string>{"plot_knee.png", "plot_imu_z.png", "plot_adaptive_K.png",
                                      "plot_adaptive_B.png", "plot_adaptive_tau.png"}));
  // The table's knee is known (a knee stop row "no", not "-").
  const std::string table = FormatComparison(c);
  const size_t row = table.find("knee stop hit");
  ASSERT_NE(row, std::string::npos) << table;
  const std::string line = table.substr(row, table.find('\n', row) - row);
  EXPECT_EQ(line.find(" - "), std::string::npos) << line;
  EXPECT_NE(line.find("no"), std::string::npos) << line;
  fs::remove_all(options.out_dir);
}

}  // namespace
}  // namespace ukemi

namespace ukemi {
namespace {

TEST(HoldPhase, StrategyNoneHoldsThePostureWithoutAController) {
  // docs/outputs.md "hold": every sample of a run without a controller, no detection, no QP,
  // no controller series; the servos keep the initial references.
  const RunResult r = Simulate(LoadSceneText(
      "include \"common/hrp4like_standing.fall\"\nscenario \"hold\"\ncontroller none\n"
      "simulate 0.1 s\n",
      UKEMI_SOURCE_DIR "/scenes/hold_test.fall"));
  ASSERT_TRUE(r.simulated) << r.messages;
  ASSERT_FALSE(r.recording.phase.empty());
  for (const std::string& phase : r.recording.phase) ASSERT_EQ(phase, "hold");
  EXPECT_FALSE(r.report.metrics.fall_detected_s.has_value());
  EXPECT_EQ(r.report.metrics.qp_solves, 0);
  EXPECT_TRUE(r.recording.controller.series_names.empty());
  // Under stiff the same start is "standing": hold is the no-controller phase only.
  const RunResult stiff = Simulate(LoadSceneText(
      "include \"common/hrp4like_standing.fall\"\nscenario \"hold\"\ncontroller stiff\n"
      "simulate 0.1 s\n",
      UKEMI_SOURCE_DIR "/scenes/hold_test.fall"));
  ASSERT_TRUE(stiff.simulated) << stiff.messages;
  EXPECT_EQ(stiff.recording.phase.front(), "standing");
}

}  // namespace
}  // namespace ukemi
