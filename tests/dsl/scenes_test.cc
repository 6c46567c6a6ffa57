// Every scenes/*.fall parses without a diagnostic, and its robot and names resolve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

std::vector<std::string> Scenes() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(UKEMI_SOURCE_DIR "/scenes"))
    if (e.path().extension() == ".fall") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Scenes, ParseAndResolve) {
  const std::vector<std::string> scenes = Scenes();
  EXPECT_GE(scenes.size(), 12u);
  for (const std::string& path : scenes) {
    SCOPED_TRACE(path);
    DiagnosticList diags;
    std::optional<Scenario> s = ParseScenarioFile(path, dsl_test::Options(), diags);
    ASSERT_TRUE(s) << diags.Format();
    EXPECT_EQ(diags.Format(), "");
    EXPECT_FALSE(s->expectations.empty());
    DiagnosticList resolve;
    EXPECT_TRUE(ResolveScenario(*s, resolve)) << resolve.Format();
    EXPECT_FALSE(s->world.robot.posture.empty());
  }
}

TEST(Scenes, EachStartsWithAComment) {
  for (const std::string& path : Scenes()) {
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << path;
  }
}

TEST(Scenes, TheDesignExampleParses) {
  // DESIGN.md §4, verbatim. Its strategy may not exist in this build yet, and its fall-detection
  // expectation needs a strategy that detects falls: those are the only errors allowed.
  const std::string text =
      "scenario \"front fall onto a mattress after a push in the back\"\n"
      "robot \"robots/hrp4like/hrp4like.urdf\" posture half_sitting at (0, 0, 0) m\n"
      "ground friction 0.8\n"
      "box mattress size (1.4, 2.0, 0.12) m at (0.95, 0, 0.06) m stiffness 3000 N/m\n"
      "push torso at (-0.1, 0, 0.2) m force (200, 0, 0) N at 0.5 s for 0.2 s\n"
      "controller adaptive period 5 ms detect tilt > 15 deg\n"
      "simulate 3 s\n"
      "expect fall detected within 0.6 s\n"
      "expect no joint limit hit\n"
      "expect imu peak < 8 g\n"
      "expect at rest by 3 s\n";
  ParseOptions o;
  o.search_dirs = {UKEMI_SOURCE_DIR};
  DiagnosticList diags;
  const auto s = ParseScenarioText(text, "design.fall", o, diags);
  for (const Diagnostic& d : diags.items()) {
    EXPECT_TRUE(d.message == "unknown strategy 'adaptive'" ||
                d.message.rfind("expectation needs fall detection", 0) == 0)
        << FormatDiagnostic(d);
  }
  if (s) {
    EXPECT_EQ(s->world.surfaces.at(1).name, "mattress");
  }
}

TEST(Scenes, DropIsOneMetreAtRest) {
  DiagnosticList diags;
  const auto s =
      ParseScenarioFile(UKEMI_SOURCE_DIR "/scenes/drop_1m.fall", dsl_test::Options(), diags);
  ASSERT_TRUE(s) << diags.Format();
  EXPECT_EQ(s->world.robot.ground_clearance, 1.0);
  EXPECT_EQ(s->world.robot.base_linear_velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(s->world.sim.duration_s, 1.5);
  EXPECT_EQ(s->world.sim.accuracy, 1e-3);  // From the included common file.
  EXPECT_EQ(s->expectations[0].kind, ExpectationKind::kFirstImpactWithin);
}

}  // namespace
}  // namespace ukemi
