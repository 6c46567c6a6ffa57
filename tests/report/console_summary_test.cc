// The console table and the compare table.
#include "report/console_summary.h"

#include <gtest/gtest.h>

#include "report/compare_report.h"
#include "report/compare_table.h"
#include "report/slug.h"
#include "tests/common/report_fixtures.h"

namespace ukemi {
namespace {

TEST(ConsoleSummaryTest, OneRowPerExpectationWithMarksMeasuredLimitAndLine) {
  const std::string ascii = FormatConsoleSummary(testing::MakeReport(), false);
  EXPECT_NE(ascii.find("PASS  no joint limit hit"), std::string::npos) << ascii;
  EXPECT_NE(ascii.find("FAIL  imu peak < 8 g"), std::string::npos) << ascii;
  EXPECT_NE(ascii.find("312.5 m/s^2"), std::string::npos);
  EXPECT_NE(ascii.find("< 78.45 m/s^2"), std::string::npos);
  EXPECT_NE(ascii.find("line 6"), std::string::npos);
  EXPECT_NE(ascii.find("FAILED: 1 of 2"), std::string::npos);
  for (unsigned char c : ascii) EXPECT_LT(c, 0x80);
  const std::string utf8 = FormatConsoleSummary(testing::MakeReport(), true);
  EXPECT_NE(utf8.find("\u2717"), std::string::npos);
  EXPECT_NE(utf8.find("\u2713"), std::string::npos);
}

TEST(ConsoleSummaryTest, NotesOneLineEach) {
  RunReport report = testing::MakeReport();
  EXPECT_EQ(FormatConsoleSummary(report, false).find("note:"), std::string::npos);
  report.notes = {"no rotor_inertia.txt beside the URDF: joints have no armature (rotor inertia 0)"};
  EXPECT_NE(FormatConsoleSummary(report, false)
                .find("  note: no rotor_inertia.txt beside the URDF: joints have no armature "
                      "(rotor inertia 0)\n"),
            std::string::npos);
}

TEST(ConsoleSummaryTest, CompareTableHasAColumnPerStrategy) {
  CompareEntry a{testing::MakeReport(), "out/none"};
  a.report.strategy = "none";
  CompareEntry b{testing::MakeReport(), "out/stiff"};
  b.report.expectations.pop_back();
  const std::string table = FormatStrategyTable({a, b}, {});
  EXPECT_NE(table.find("strategy"), std::string::npos);
  EXPECT_NE(table.find("none"), std::string::npos);
  EXPECT_NE(table.find("stiff"), std::string::npos);
  for (const char* row : {"IMU peak", "joint limit hits", "max torque ratio", "first impact",
                          "rest time", "passed"})
    EXPECT_NE(table.find(row), std::string::npos) << row;
  const nlohmann::ordered_json j = CompareJson({a, b});
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][0]["strategy"], "none");
  EXPECT_EQ(j["runs"][1]["passed"], true);
  EXPECT_EQ(j["runs"][0]["passed"], false);
}

TEST(SlugTest, LowercaseAlnumWithSingleUnderscores) {
  EXPECT_EQ(Slugify("Front fall (200 N)"), "front_fall_200_n");
  EXPECT_EQ(Slugify("  drop_1m  "), "drop_1m");
  EXPECT_EQ(Slugify("***"), "scenario");
}

}  // namespace
}  // namespace ukemi
