// `expect` lines: each form fills an ExpectationSpec with its text, location and SI limits.
#include <gtest/gtest.h>

#include "dsl/lexer.h"
#include "dsl/parser.h"
#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

using dsl_test::MustParse;

ExpectationSpec One(const std::string& line) {
  const Scenario s = MustParse("simulate 3 s\nexpect " + line + "\n");
  EXPECT_EQ(s.expectations.size(), 1u);
  return s.expectations.empty() ? ExpectationSpec{} : s.expectations[0];
}

TEST(Expect, ForStrategiesKeepsOnlyThoseThatApply) {
  const std::string text = "controller stiff\nexpect no joint limit hit for none, stiff\n"
                           "expect fall detected within 1 s for stiff\nexpect at rest by 2 s\n";
  const Scenario s = MustParse(text);
  ASSERT_EQ(s.expectations.size(), 3u);
  EXPECT_EQ(s.expectations[0].strategies, (std::vector<std::string>{"none", "stiff"}));
  EXPECT_EQ(s.expectations[1].kind, ExpectationKind::kFallDetectedWithin);
  EXPECT_EQ(s.expectations[1].text, "fall detected within 1 s for stiff");
  EXPECT_TRUE(s.expectations[2].strategies.empty());
  // Under none, the fall-detection expectation is left out instead of refused.
  ParseOptions o = dsl_test::Options();
  o.strategy = "none";
  const dsl_test::Parsed p = dsl_test::Parse(dsl_test::kRobotLine + text, o);
  ASSERT_TRUE(p.scenario.has_value()) << p.text();
  ASSERT_EQ(p.scenario->expectations.size(), 2u);
  EXPECT_EQ(p.scenario->expectations[0].kind, ExpectationKind::kNoJointLimitHit);
  EXPECT_EQ(p.scenario->expectations[1].kind, ExpectationKind::kAtRestBy);
}

TEST(Expect, ForUnknownStrategyIsAnError) {
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine + "expect at rest by 1 s for stif\n"),
            R"(t.fall:2:27: error: unknown strategy 'stif'
  expect at rest by 1 s for stif
                            ^~~~
  hint: did you mean 'stiff'? strategies: none, stiff, oneshot, zero, adaptive, adaptive_mpc
)");
  EXPECT_NE(dsl_test::Errors(dsl_test::kRobotLine + "expect at rest by 1 s for\n").find("expected a strategy name after 'for'"),
            std::string::npos);
}

TEST(Expect, NoJointLimitHit) {
  const ExpectationSpec e = One("no joint limit hit");
  EXPECT_EQ(e.kind, ExpectationKind::kNoJointLimitHit);
  EXPECT_EQ(e.text, "no joint limit hit");
  EXPECT_EQ(e.where.line, 3);
  EXPECT_EQ(e.where.column, 8);
  EXPECT_EQ(e.where.length, 18);
  EXPECT_EQ(e.unit, "");
}

TEST(Expect, ImuPeakInGOrSi) {
  const ExpectationSpec e = One("imu peak < 8 g   # comment");
  EXPECT_EQ(e.kind, ExpectationKind::kImuPeakBelow);
  EXPECT_EQ(e.text, "imu peak < 8 g");
  EXPECT_DOUBLE_EQ(e.limit, 8 * 9.80665);
  EXPECT_EQ(e.unit, "m/s^2");
  EXPECT_EQ(One("imu peak < 50 m/s^2").limit, 50);
}

TEST(Expect, TorquesWithinLimits) {
  EXPECT_EQ(One("torques within limits").kind, ExpectationKind::kTorquesWithinLimits);
}

TEST(Expect, FirstContactOn) {
  const Scenario s = MustParse("expect first contact on {R_foot, \"L_foot\"}\n");
  const ExpectationSpec& e = s.expectations.at(0);
  EXPECT_EQ(e.kind, ExpectationKind::kFirstContactOn);
  EXPECT_EQ(e.bodies, (std::vector<std::string>{"R_foot", "L_foot"}));
  ASSERT_EQ(s.robot_names.size(), 2u);
  EXPECT_EQ(s.robot_names[1].name, "L_foot");
  EXPECT_EQ(s.robot_names[1].kind, RobotNameRef::Kind::kContactBody);
  EXPECT_EQ(s.robot_names[1].where.column, 34);
}

TEST(Expect, AtRestBy) {
  const ExpectationSpec e = One("at rest by 2500 ms");
  EXPECT_EQ(e.kind, ExpectationKind::kAtRestBy);
  EXPECT_DOUBLE_EQ(e.limit, 2.5);
  EXPECT_EQ(e.unit, "s");
}

TEST(Expect, AtRestWithinOfImpact) {
  const ExpectationSpec e = One("at rest within 2 s of impact");
  EXPECT_EQ(e.kind, ExpectationKind::kAtRestAfterImpact);
  EXPECT_DOUBLE_EQ(e.limit, 2.0);
  EXPECT_EQ(e.unit, "s");
  EXPECT_NE(dsl_test::Errors(dsl_test::kRobotLine + "expect at rest within 2 s\n").find("error"),
            std::string::npos);
}

TEST(Expect, AtRestWithinOfLastImpact) {
  const ExpectationSpec e = One("at rest within 1500 ms of last impact");
  EXPECT_EQ(e.kind, ExpectationKind::kAtRestAfterLastImpact);
  EXPECT_DOUBLE_EQ(e.limit, 1.5);
  EXPECT_EQ(e.unit, "s");
  EXPECT_EQ(One("at rest within 2 s of impact").kind, ExpectationKind::kAtRestAfterImpact);
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine + "expect at rest within 1 s of last\n"),
            R"(t.fall:2:34: error: expected 'impact', got end of line
  expect at rest within 1 s of last
                                   ^
)");
}

TEST(Expect, KChatterIsAPlainNumber) {
  const ExpectationSpec e = One("k chatter < 3");
  EXPECT_EQ(e.kind, ExpectationKind::kKChatterBelow);
  EXPECT_DOUBLE_EQ(e.limit, 3.0);
  EXPECT_EQ(e.unit, "");
  EXPECT_EQ(e.text, "k chatter < 3");
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine + "simulate 3 s\nexpect k chatter < 3 g\n"),
            R"(t.fall:3:22: error: expected a plain number, got 'g'
  expect k chatter < 3 g
                       ^
  hint: 'g' is an acceleration
)");
  EXPECT_NE(dsl_test::Errors(dsl_test::kRobotLine + "expect k chatter < 0\n")
                .find("error: the limit must be positive, got '0'"),
            std::string::npos);
}

TEST(Expect, QpFailuresInPercentStoredAsAFraction) {
  const ExpectationSpec e = One("qp failures < 1 %");
  EXPECT_EQ(e.kind, ExpectationKind::kQpFailuresBelow);
  EXPECT_DOUBLE_EQ(e.limit, 0.01);
  EXPECT_EQ(e.unit, "");
  EXPECT_DOUBLE_EQ(One("qp failures < 0.5%").limit, 0.005);
  // A plain number would be ambiguous (0.01 or 1 %?): the unit is required.
  EXPECT_EQ(dsl_test::Errors(dsl_test::kRobotLine + "expect qp failures < 1\n"),
            R"(t.fall:2:22: error: missing unit after '1': expected a percentage (%)
  expect qp failures < 1
                       ^
)");
}

TEST(Expect, ComRiseAfterLastImpact) {
  const ExpectationSpec e = One("com rise < 3 cm after last impact");
  EXPECT_EQ(e.kind, ExpectationKind::kComRiseBelow);
  EXPECT_DOUBLE_EQ(e.limit, 0.03);
  EXPECT_EQ(e.unit, "m");
  EXPECT_NE(dsl_test::Errors(dsl_test::kRobotLine + "expect com rise < 3 s after last impact\n")
                .find("error: expected a length (mm, cm, m), got 's'"),
            std::string::npos);
}

TEST(Expect, MaxContactForce) {
  const ExpectationSpec e = One("max contact force on R_hand < 400 N");
  EXPECT_EQ(e.kind, ExpectationKind::kMaxContactForceBelow);
  EXPECT_EQ(e.bodies, std::vector<std::string>{"R_hand"});
  EXPECT_EQ(e.limit, 400);
  EXPECT_EQ(e.unit, "N");
}

TEST(Expect, ComHeightAtEnd) {
  const ExpectationSpec e = One("com height > 30 cm at end");
  EXPECT_EQ(e.kind, ExpectationKind::kComHeightAboveAtEnd);
  EXPECT_DOUBLE_EQ(e.limit, 0.3);
  EXPECT_EQ(e.unit, "m");
}

TEST(Expect, HandsLandNearBip) {
  // It needs the fall controller's landing search: a strategy that detects falls.
  const Scenario s = MustParse("controller stiff\nexpect hands land within 5 cm of bip\n");
  ASSERT_EQ(s.expectations.size(), 1u);
  const ExpectationSpec& e = s.expectations[0];
  EXPECT_EQ(e.kind, ExpectationKind::kHandsLandNearBip);
  EXPECT_DOUBLE_EQ(e.limit, 0.05);
  EXPECT_EQ(e.unit, "m");
}

TEST(Expect, FirstImpactWithin) {
  const ExpectationSpec e = One("first impact within [0.44 s, 460 ms]");
  EXPECT_EQ(e.kind, ExpectationKind::kFirstImpactWithin);
  EXPECT_EQ(e.limit, 0.44);
  EXPECT_DOUBLE_EQ(e.limit2, 0.46);
  EXPECT_EQ(e.unit, "s");
  EXPECT_EQ(e.text, "first impact within [0.44 s, 460 ms]");
}

/// The forms that need fall detection cannot reach a Scenario while no strategy of this build
/// detects falls (see diagnostics_test); their syntax tree is checked here.
ExpectNode Node(const std::string& line) {
  SourceSet sources;
  DiagnosticList diags;
  Reporter reporter(sources, diags);
  const std::string& text = sources.Add("t.fall", "expect " + line + "\n");
  std::vector<Statement> st =
      Parser(Lexer(text, "t.fall", reporter).Tokenize(), reporter).ParseFile();
  reporter.Flush();
  EXPECT_EQ(diags.Format(), "");
  EXPECT_EQ(st.size(), 1u);
  return st.empty() || !st[0].expect ? ExpectNode{} : *st[0].expect;
}

TEST(Expect, FallDetectedWithin) {
  const ExpectNode e = Node("fall detected within 600 ms");
  EXPECT_EQ(e.kind, ExpectationKind::kFallDetectedWithin);
  EXPECT_DOUBLE_EQ(std::get<Quantity>(e.limit->data).si, 0.6);
}

TEST(Expect, NoFallDetected) {
  EXPECT_EQ(Node("no fall detected").kind, ExpectationKind::kNoFallDetected);
}

TEST(Expect, NoFallSingularity) {
  EXPECT_EQ(Node("no fall singularity at impact").kind, ExpectationKind::kNoFallSingularity);
}

TEST(Expect, SeveralInOrder) {
  const Scenario s =
      MustParse("expect no joint limit hit\nexpect torques within limits\nexpect imu peak < 8 g\n");
  ASSERT_EQ(s.expectations.size(), 3u);
  EXPECT_EQ(s.expectations[2].where.line, 4);
}

}  // namespace
}  // namespace ukemi
