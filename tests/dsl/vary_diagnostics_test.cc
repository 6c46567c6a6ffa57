// Exact diagnostics for bad `vary` lines and `--vary` (docs/scenario-language.md "vary"): keys
// are resolved and values checked as `--set` does it, at the line's own location.
#include <gtest/gtest.h>

#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

using dsl_test::kRobotLine;

const std::string kPush = "push torso force (40, 0, 0) N at 0.5 s for 0.1 s\n";

std::string Errors(const std::string& vary, const ParseOptions& o = dsl_test::Options()) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + kPush + vary, o);
  EXPECT_FALSE(p.scenario.has_value());
  return p.text();
}

TEST(VaryDiagnostic, UnknownStatementInKey) {
  EXPECT_EQ(Errors("vary pussh.1.start from 0.1 s to 0.5 s step 0.1 s\n"),
            R"(t.fall:3:6: error: unknown statement 'pussh'
  vary pussh.1.start from 0.1 s to 0.5 s step 0.1 s
       ^~~~~
  hint: did you mean 'push'?
)");
}

TEST(VaryDiagnostic, UnknownPropertyInKey) {
  EXPECT_EQ(Errors("vary push.1.strat in {0.1 s, 0.2 s}\n"),
            R"(t.fall:3:13: error: unknown property 'strat' for 'push'
  vary push.1.strat in {0.1 s, 0.2 s}
              ^~~~~
  hint: did you mean 'start'?
)");
}

TEST(VaryDiagnostic, DerivedPushKeyIsSuggested) {
  EXPECT_EQ(Errors("vary push.1.magnitud in {1 N}\n"),
            R"(t.fall:3:13: error: unknown property 'magnitud' for 'push'
  vary push.1.magnitud in {1 N}
              ^~~~~~~~
  hint: did you mean 'magnitude'?
)");
}

TEST(VaryDiagnostic, NoSuchPush) {
  EXPECT_EQ(Errors("vary push.2.start in {0.1 s}\n"),
            R"(t.fall:3:11: error: no push 2: the scenario has 1 push
  vary push.2.start in {0.1 s}
            ^
)");
}

TEST(VaryDiagnostic, WrongUnit) {
  EXPECT_EQ(Errors("vary push.1.start from 0.1 m to 0.5 s step 0.1 s\n"),
            R"(t.fall:3:28: error: expected a duration (ms, s), got 'm'
  vary push.1.start from 0.1 m to 0.5 s step 0.1 s
                             ^
  hint: 'm' is a length
)");
}

TEST(VaryDiagnostic, MissingUnitInList) {
  EXPECT_EQ(Errors("vary push.1.magnitude in {100 N, 200}\n"),
            R"(t.fall:3:34: error: missing unit after '200': expected a force (N)
  vary push.1.magnitude in {100 N, 200}
                                   ^~~
)");
}

TEST(VaryDiagnostic, ValueOutOfRange) {
  EXPECT_EQ(Errors("vary push.1.duration in {0.1 s, -0.2 s}\n"),
            R"(t.fall:3:33: error: the push duration must be positive, got '-0.2 s'
  vary push.1.duration in {0.1 s, -0.2 s}
                                  ^~~~~~
)");
}

TEST(VaryDiagnostic, StepOfTheWrongSign) {
  EXPECT_EQ(
      Errors("vary push.1.start from 0.5 s to 0.1 s step 0.1 s\n"),
      R"(t.fall:3:44: error: the step has the wrong sign: from 0.5 s to 0.1 s needs a negative step, got '0.1 s'
  vary push.1.start from 0.5 s to 0.1 s step 0.1 s
                                             ^~~~~
)");
}

TEST(VaryDiagnostic, ZeroStep) {
  EXPECT_EQ(Errors("vary push.1.start from 0.1 s to 0.5 s step 0 s\n"),
            R"(t.fall:3:44: error: the step must not be zero, got '0 s'
  vary push.1.start from 0.1 s to 0.5 s step 0 s
                                             ^~~
)");
}

TEST(VaryDiagnostic, EmptyUniformRange) {
  EXPECT_EQ(
      Errors("vary push.1.start uniform 0.5 s .. 0.1 s samples 10 seed 1\n"),
      R"(t.fall:3:36: error: empty range: the upper bound '0.1 s' must be above the lower bound '0.5 s'
  vary push.1.start uniform 0.5 s .. 0.1 s samples 10 seed 1
                                     ^~~~~
)");
}

TEST(VaryDiagnostic, EmptyList) {
  EXPECT_EQ(Errors("vary push.1.start in {}\n"),
            R"(t.fall:3:23: error: empty list: 'vary push.1.start in {...}' needs a value
  vary push.1.start in {}
                        ^
)");
}

TEST(VaryDiagnostic, ZeroSamples) {
  EXPECT_EQ(Errors("vary push.1.start uniform 0.1 s .. 0.5 s samples 0 seed 1\n"),
            R"(t.fall:3:50: error: the number of samples must be positive, got '0'
  vary push.1.start uniform 0.1 s .. 0.5 s samples 0 seed 1
                                                   ^
)");
}

TEST(VaryDiagnostic, SeedTooLarge) {
  EXPECT_EQ(Errors("vary push.1.start uniform 0.1 s .. 0.5 s samples 2 seed 100000000000\n"),
            R"(t.fall:3:57: error: integer '100000000000' is too large
  vary push.1.start uniform 0.1 s .. 0.5 s samples 2 seed 100000000000
                                                          ^~~~~~~~~~~~
)");
}

TEST(VaryDiagnostic, RangeOverAVector) {
  EXPECT_EQ(
      Errors("vary push.1.force from 1 N to 2 N step 1 N\n"),
      R"(t.fall:3:19: error: 'from ... to ... step' needs a number, and 'push.1.force' is not one
  vary push.1.force from 1 N to 2 N step 1 N
                    ^~~~
  hint: list its values: vary push.1.force in {v1, v2, ...}
)");
}

TEST(VaryDiagnostic, TooManyRuns) {
  EXPECT_EQ(Errors("vary push.1.magnitude from 0 N to 2000 N step 1 N\n"
                   "vary push.1.direction from 0 deg to 359 deg step 0.5 deg\n"),
            R"(t.fall:4:6: error: the sweep has 1438719 runs, more than the limit of 1000000
  vary push.1.direction from 0 deg to 359 deg step 0.5 deg
       ^~~~~~~~~~~~~~~~
  hint: use fewer values, or allow it with --max-runs 1438719
)");
}

TEST(VaryDiagnostic, TooManyRunsAllowedByMaxRuns) {
  ParseOptions o = dsl_test::Options();
  o.max_runs = 1438719;
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + kPush +
                          "vary push.1.magnitude from 0 N to 2000 N step 1 N\n"
                          "vary push.1.direction from 0 deg to 359 deg step 0.5 deg\n",
                      o);
  EXPECT_TRUE(p.scenario.has_value()) << p.text();
}

TEST(VaryDiagnostic, UniformSampleCountsDiffer) {
  EXPECT_EQ(
      Errors("vary push.1.start uniform 0.1 s .. 0.5 s samples 10 seed 1\n"
             "vary push.1.magnitude uniform 10 N .. 50 N samples 20 seed 2\n"),
      R"(t.fall:4:6: error: uniform lines are zipped by sample index and need the same number of samples: 20 here, 10 at line 3
  vary push.1.magnitude uniform 10 N .. 50 N samples 20 seed 2
       ^~~~~~~~~~~~~~~~
  hint: give every uniform line the same 'samples'
)");
}

TEST(VaryDiagnostic, VariedTwice) {
  EXPECT_EQ(Errors("vary push.1.start in {0.1 s}\nvary push.1.start in {0.2 s}\n"),
            R"(t.fall:4:6: error: 'push.1.start' is varied twice
  vary push.1.start in {0.2 s}
       ^~~~~~~~~~~~
t.fall:3:6: note: first varied here
  vary push.1.start in {0.1 s}
       ^~~~~~~~~~~~
)");
}

TEST(VaryDiagnostic, MissingStep) {
  EXPECT_EQ(Errors("vary push.1.start from 0.1 s to 0.5 s\n"),
            R"(t.fall:3:38: error: expected 'step' after the value of 'to', got end of line
  vary push.1.start from 0.1 s to 0.5 s
                                       ^
  hint: syntax: vary KEY from A to B step S | vary KEY in {v1, v2, ...} | vary KEY uniform A .. B samples N seed S
)");
}

TEST(VaryDiagnostic, UnknownForm) {
  EXPECT_EQ(
      Errors("vary push.1.start between 0.1 s\n"),
      R"(t.fall:3:19: error: expected 'from', 'in' or 'uniform' after 'push.1.start', got 'between'
  vary push.1.start between 0.1 s
                    ^~~~~~~
  hint: syntax: vary KEY from A to B step S | vary KEY in {v1, v2, ...} | vary KEY uniform A .. B samples N seed S
)");
}

TEST(VaryDiagnostic, MissingKey) {
  EXPECT_EQ(Errors("vary\n"), R"(t.fall:3:5: error: missing the key after 'vary'
  vary
      ^
  hint: syntax: vary KEY from A to B step S | vary KEY in {v1, v2, ...} | vary KEY uniform A .. B samples N seed S
)");
}

TEST(VaryDiagnostic, UnclosedList) {
  EXPECT_EQ(Errors("vary push.1.start in {0.1 s, 0.2 s\n"),
            R"(t.fall:3:35: error: expected '}' to close the list, got end of line
  vary push.1.start in {0.1 s, 0.2 s
                                    ^
)");
}

TEST(VaryDiagnostic, CommandLineVaryPointsIntoItsPseudoFile) {
  ParseOptions o = dsl_test::Options();
  o.variations = {"push.1.start in {0.1 s}", "ground.fricton from 0.5 to 0.9 step 0.1"};
  EXPECT_EQ(Errors("", o), R"(--vary:2:8: error: unknown property 'fricton' for 'ground'
  ground.fricton from 0.5 to 0.9 step 0.1
         ^~~~~~~
  hint: did you mean 'friction'?
)");
}

}  // namespace
}  // namespace ukemi
