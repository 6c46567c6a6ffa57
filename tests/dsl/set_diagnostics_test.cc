// Exact diagnostics for `--set KEY=VALUE` and `--strategy`: they point into the pseudo-files
// `--set` (line N = the N-th override) and `--strategy` (docs/scenario-language.md §6).
#include <gtest/gtest.h>

#include "controller/strategies.h"
#include "dsl/suggest.h"
#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

using dsl_test::kRobotLine;

/// The known-strategy list of this build, as hints print it.
std::string Known() { return JoinNames(KnownStrategies()); }

TEST(SetDiagnostic, SetUnknownStatement) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"grund.friction", "0.5"});
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine, o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(--set:1:1: error: unknown statement 'grund'
  grund.friction=0.5
  ^~~~~
  hint: did you mean 'ground'?
)");
}

TEST(SetDiagnostic, SetUnknownProperty) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"ground.fricton", "0.5"});
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine, o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(--set:1:8: error: unknown property 'fricton' for 'ground'
  ground.fricton=0.5
         ^~~~~~~
  hint: did you mean 'friction'?
)");
}

TEST(SetDiagnostic, SetWrongUnit) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"controller.period", "2 m"});
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine, o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(--set:1:21: error: expected a duration (ms, s), got 'm'
  controller.period=2 m
                      ^
  hint: 'm' is a length
)");
}

TEST(SetDiagnostic, SetIndexOutOfRange) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"push.2.start", "0.6 s"});
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "push torso force (1, 0, 0) N at 1 s for 0.1 s\n", o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(--set:1:6: error: no push 2: the scenario has 1 push
  push.2.start=0.6 s
       ^
)");
}

TEST(SetDiagnostic, SetTrailingText) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"simulate.accuracy", "1e-4 1e-5"});
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine, o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(--set:1:24: error: unexpected '1e-5' after the value of 'simulate.accuracy'
  simulate.accuracy=1e-4 1e-5
                         ^~~~
)");
}

TEST(SetDiagnostic, SetBadShape) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"push.start", "1 s"});
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine, o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(
      p.text(),
      R"(--set:1:1: error: expected a key like 'push.N.PROPERTY (N counts from 1)', got 'push.start'
  push.start=1 s
  ^~~~~~~~~~
)");
}

TEST(SetDiagnostic, SetUnknownBoxName) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"box.crat.at", "(1, 0) m"});
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "box crate size (1, 1, 1) m at (2, 0) m\n", o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(--set:1:5: error: no box named 'crat'
  box.crat.at=(1, 0) m
      ^~~~
  hint: did you mean 'crate'? box names: crate
)");
}

TEST(SetDiagnostic, SetValueOutOfRange) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"duration", "5 s"});
  o.overrides.push_back({"ground.friction", "-1"});
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine, o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(--set:2:17: error: friction must not be negative, got '-1'
  ground.friction=-1
                  ^~
)");
}

TEST(SetDiagnostic, SetPushAfterTheEnd) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"duration", "1 s"});
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "push torso force (1, 0, 0) N at 1 s for 0.1 s\n", o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:41: error: push ends at 1.1 s, after the simulation ends (1 s)
  push torso force (1, 0, 0) N at 1 s for 0.1 s
                                          ^~~~~
  hint: shorten or move the push, or lengthen 'simulate'
)");
}

TEST(SetDiagnostic, StrategyOptionUnknown) {
  ParseOptions o = dsl_test::Options();
  o.strategy = "stif";
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine, o);
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(--strategy:1:1: error: unknown strategy 'stif'
  stif
  ^~~~
  hint: did you mean 'stiff'? known strategies: )" +
                          Known() + R"(
)");
}
}  // namespace
}  // namespace ukemi
