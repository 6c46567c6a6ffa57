// `vary` lines and `--vary` (docs/scenario-language.md "vary"): what each form becomes in
// Scenario::variations. The runs they make are tested with the sweep plan (tests/sweep/).
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/lexer.h"
#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

const std::string kPush = "push torso force (30, 40, -5) N at 0.5 s for 0.1 s\n";

TEST(Vary, RangeInTheUnitWritten) {
  const Scenario s =
      dsl_test::MustParse(kPush + "vary push.1.start from 100 ms to 300 ms step 50 ms\n");
  ASSERT_EQ(s.variations.size(), 1u);
  const Variation& v = s.variations[0];
  EXPECT_EQ(v.key, "push.1.start");
  EXPECT_EQ(v.set_key, "push.1.start");
  EXPECT_EQ(v.form, Variation::Form::kRange);
  EXPECT_EQ(v.count, 5u);
  EXPECT_DOUBLE_EQ(v.first, 0.1);
  EXPECT_DOUBLE_EQ(v.step, 0.05);
  EXPECT_EQ(v.unit, "s");
  EXPECT_EQ(v.written_unit, "ms");
  EXPECT_DOUBLE_EQ(v.written_to_si, 1e-3);
  EXPECT_EQ(v.where.line, 3);
  EXPECT_EQ(v.where.column, 6);
}

TEST(Vary, RangeEndIsIncludedDespiteRounding) {
  const Scenario s = dsl_test::MustParse(kPush + "vary ground.friction from 0.1 to 0.7 step 0.1\n");
  ASSERT_EQ(s.variations.size(), 1u);
  EXPECT_EQ(s.variations[0].count, 7u);
  EXPECT_EQ(s.variations[0].unit, "");
}

TEST(Vary, DescendingRange) {
  const Scenario s = dsl_test::MustParse(kPush + "vary duration from 3 s to 2 s step -0.25 s\n");
  ASSERT_EQ(s.variations.size(), 1u);
  EXPECT_EQ(s.variations[0].count, 5u);
  EXPECT_EQ(s.variations[0].set_key, "duration");
}

TEST(Vary, ListKeepsTheValuesAsWritten) {
  const Scenario s = dsl_test::MustParse(
      kPush + "vary push.1.force in {(1, 0, 0) N, (0, 2, 0) N}\nvary strategy in {none, stiff}\n");
  ASSERT_EQ(s.variations.size(), 2u);
  EXPECT_EQ(s.variations[0].texts, (std::vector<std::string>{"(1, 0, 0) N", "(0, 2, 0) N"}));
  EXPECT_TRUE(std::isnan(s.variations[0].si[0]));
  EXPECT_EQ(s.variations[1].texts, (std::vector<std::string>{"none", "stiff"}));
}

TEST(Vary, UniformSamples) {
  const Scenario s =
      dsl_test::MustParse(kPush + "vary push.1.start uniform 0.1 s .. 0.4 s samples 8 seed 42\n");
  ASSERT_EQ(s.variations.size(), 1u);
  const Variation& v = s.variations[0];
  EXPECT_EQ(v.form, Variation::Form::kUniform);
  EXPECT_EQ(v.count, 8u);
  EXPECT_EQ(v.seed, 42u);
  EXPECT_DOUBLE_EQ(v.low, 0.1);
  EXPECT_DOUBLE_EQ(v.high, 0.4);
}

TEST(Vary, DerivedPushKeysKeepTheBaseForce) {
  const Scenario s = dsl_test::MustParse(kPush +
                                         "vary push.1.magnitude in {100 N, 200 N}\n"
                                         "vary push.1.direction in {0 deg, 90 deg}\n");
  ASSERT_EQ(s.variations.size(), 2u);
  EXPECT_EQ(s.variations[0].derived, Variation::Derived::kPushMagnitude);
  EXPECT_EQ(s.variations[1].derived, Variation::Derived::kPushDirection);
  EXPECT_EQ(s.variations[0].set_key, "push.1.force");
  EXPECT_EQ(s.variations[0].push, 1);
  EXPECT_EQ(s.variations[0].base_force_N, (std::array<double, 3>{30, 40, -5}));
  EXPECT_DOUBLE_EQ(s.variations[1].si[1], M_PI / 2);
}

TEST(Vary, DerivedKeysSeeTheSetOverrides) {
  ParseOptions o = dsl_test::Options();
  o.overrides.push_back({"push.1.force", "(0, 10, 1) N"});
  const Scenario s = dsl_test::MustParse(kPush + "vary push.1.magnitude in {100 N}\n", o);
  ASSERT_EQ(s.variations.size(), 1u);
  EXPECT_EQ(s.variations[0].base_force_N, (std::array<double, 3>{0, 10, 1}));
}

TEST(Vary, CommandLineVaryComesAfterTheFile) {
  ParseOptions o = dsl_test::Options();
  o.variations = {"simulate.accuracy in {1e-3, 1e-4}"};
  const Scenario s = dsl_test::MustParse(kPush + "vary push.1.start in {0.1 s}\n", o);
  ASSERT_EQ(s.variations.size(), 2u);
  EXPECT_EQ(s.variations[1].key, "simulate.accuracy");
  EXPECT_EQ(s.variations[1].where.file, "--vary");
}

TEST(Vary, LineContinuation) {
  const Scenario s = dsl_test::MustParse(kPush + "vary push.1.start \\\n  in {0.1 s, 0.2 s}\n");
  ASSERT_EQ(s.variations.size(), 1u);
  EXPECT_EQ(s.variations[0].count, 2u);
}

TEST(Vary, IntegerRange) {
  const Scenario s =
      dsl_test::MustParse(kPush + "vary controller.mpc_horizon from 5 to 20 step 5\n");
  ASSERT_EQ(s.variations.size(), 1u);
  EXPECT_TRUE(s.variations[0].integer);
  EXPECT_EQ(s.variations[0].count, 4u);
}

TEST(Vary, LexerMakesTheKeyOneWordOnlyOnVaryLines) {
  DiagnosticList diags;
  SourceSet sources;
  Reporter reporter(sources, diags);
  sources.Add("t", "vary push.1.start uniform 0..1 samples 2 seed 3\n");
  const std::vector<Token> tokens =
      Lexer("vary push.1.start uniform 0..1 samples 2 seed 3\n", "t", reporter).Tokenize();
  ASSERT_GE(tokens.size(), 6u);
  EXPECT_EQ(tokens[1].text, "push.1.start");
  EXPECT_EQ(tokens[3].text, "0");
  EXPECT_EQ(tokens[4].text, "..");
  EXPECT_EQ(tokens[5].text, "1");
  reporter.Flush();
  EXPECT_EQ(diags.Format(), "");
}

TEST(Vary, DotsAreStillAnErrorElsewhere) {
  const std::string errors = dsl_test::Errors(dsl_test::kRobotLine + "ground.friction 0.5\n");
  EXPECT_NE(errors.find("unexpected character '.'"), std::string::npos) << errors;
}

TEST(Vary, IgnoredByASingleRun) {
  const Scenario s = dsl_test::MustParse(kPush + "vary push.1.start in {0.1 s, 0.2 s}\n");
  ASSERT_EQ(s.world.pushes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.world.pushes[0].start_s, 0.5);
}

}  // namespace
}  // namespace ukemi
