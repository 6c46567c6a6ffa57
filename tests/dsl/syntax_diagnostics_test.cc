// Exact diagnostics for syntax and unit errors: the whole formatted text — location, message,
// source line, caret, hint — is a contract (docs/scenario-language.md §8).
#include <gtest/gtest.h>

#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

using dsl_test::kRobotLine;

TEST(SyntaxDiagnostic, UnknownStatementDidYouMean) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "pussh torso force (1, 0, 0) N at 1 s for 0.1 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:1: error: unknown statement 'pussh'
  pussh torso force (1, 0, 0) N at 1 s for 0.1 s
  ^~~~~
  hint: did you mean 'push'?
)");
}

TEST(SyntaxDiagnostic, UnknownStatementListsStatements) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "frobnicate 3\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:1: error: unknown statement 'frobnicate'
  frobnicate 3
  ^~~~~~~~~~
  hint: statements: scenario, include, robot, joint, drop, ground, box, table, plane, wall, mattress, push, impulse, controller, simulate, camera, video, snapshot, expect, vary
)");
}

TEST(SyntaxDiagnostic, StatementMustStartWithAWord) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "(1, 2)\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:1: error: expected a statement, got '('
  (1, 2)
  ^
)");
}

TEST(SyntaxDiagnostic, UnknownPropertyDidYouMean) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "ground fricton 0.5\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:8: error: unknown property 'fricton' for 'ground'
  ground fricton 0.5
         ^~~~~~~
  hint: did you mean 'friction'?
)");
}

TEST(SyntaxDiagnostic, UnknownPropertyListsProperties) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "drop to 1 m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:6: error: unknown property 'to' for 'drop'
  drop to 1 m
       ^~
  hint: 'drop' takes: from
)");
}

TEST(SyntaxDiagnostic, MultiWordPropertySecondWord) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 2 s max stp 1 ms\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:18: error: expected 'step' after 'max', got 'stp'
  simulate 2 s max stp 1 ms
                   ^~~
  hint: did you mean 'step'?
)");
}

TEST(SyntaxDiagnostic, DuplicateProperty) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "ground friction 0.5 friction 0.6\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:21: error: duplicate property 'friction'
  ground friction 0.5 friction 0.6
                      ^~~~~~~~
t.fall:2:8: note: first given here
  ground friction 0.5 friction 0.6
         ^~~~~~~~
)");
}

TEST(SyntaxDiagnostic, ExpectedAQuotedString) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "scenario front\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:10: error: expected a quoted string, got 'front'
  scenario front
           ^~~~~
  hint: write it in quotes: "front"
)");
}

TEST(SyntaxDiagnostic, UnterminatedString) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "scenario \"front fall\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:10: error: unterminated string
  scenario "front fall
           ^~~~~~~~~~~
  hint: close it with '"' on the same line
)");
}

TEST(SyntaxDiagnostic, UnexpectedCharacter) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 3 s ; accuracy 1e-3\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:14: error: unexpected character ';'
  simulate 3 s ; accuracy 1e-3
               ^
)");
}

TEST(SyntaxDiagnostic, MissingSurfaceName) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "box size (1, 1, 1) m at (0, 0) m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:5: error: missing the surface name after 'box'
  box size (1, 1, 1) m at (0, 0) m
      ^~~~
  hint: syntax: box NAME size (sx, sy, sz) m at (x, y[, z]) m [rotated (r, p, y) deg] [color (r, g, b)] [material ...]
)");
}

TEST(SyntaxDiagnostic, WrongComponentCount) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "push torso force (1, 2) N at 1 s for 0.1 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:18: error: expected 3 components (x, y, z), got 2
  push torso force (1, 2) N at 1 s for 0.1 s
                   ^~~~~~
)");
}

TEST(SyntaxDiagnostic, UnitInsideAVector) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "push torso force (1 N, 2, 3) N at 1 s for 0.1 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:21: error: expected ',' or ')', got 'N'
  push torso force (1 N, 2, 3) N at 1 s for 0.1 s
                      ^
  hint: write the unit once, after the ')': (x, y, z) N
)");
}

TEST(SyntaxDiagnostic, ArmatureOfTheWrongDimension) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "joint R_KNEE_P armature 0.1 N*m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:29: error: expected a mass or an inertia (kg, kg*m^2), got 'N*m'
  joint R_KNEE_P armature 0.1 N*m
                              ^~~
  hint: 'N*m' is a torque
)");
}

TEST(SyntaxDiagnostic, ExpectationWordMisspelt) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "expect imu peek < 8 g\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:12: error: expected 'peak', got 'peek'
  expect imu peek < 8 g
             ^~~~
  hint: did you mean 'peak'?
)");
}

TEST(SyntaxDiagnostic, UnknownExpectation) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "expect everything fine\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:8: error: unknown expectation 'everything'
  expect everything fine
         ^~~~~~~~~~
  hint: expectations: no joint limit hit; imu peak < 8 g; torques within limits; fall detected within 0.6 s; no fall detected; first contact on {R_foot, L_foot}; at rest by 3 s; at rest within 2 s of impact; at rest within 1.5 s of last impact; no fall singularity at impact; max contact force on R_hand < 400 N; com height > 0.3 m at end; com rise < 3 cm after last impact; first impact within [0.44 s, 0.46 s]; hands land within 5 cm of bip; k chatter < 3; qp failures < 1 %
)");
}

TEST(SyntaxDiagnostic, MissingExpectation) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "expect\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:1: error: missing expectation after 'expect'
  expect
  ^~~~~~
  hint: expectations: no joint limit hit; imu peak < 8 g; torques within limits; fall detected within 0.6 s; no fall detected; first contact on {R_foot, L_foot}; at rest by 3 s; at rest within 2 s of impact; at rest within 1.5 s of last impact; no fall singularity at impact; max contact force on R_hand < 400 N; com height > 0.3 m at end; com rise < 3 cm after last impact; first impact within [0.44 s, 0.46 s]; hands land within 5 cm of bip; k chatter < 3; qp failures < 1 %
)");
}

TEST(SyntaxDiagnostic, TextAfterAnExpectation) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "expect no joint limit hit at all\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:27: error: unexpected 'at' after the expectation
  expect no joint limit hit at all
                            ^~
)");
}

TEST(SyntaxDiagnostic, IncompletePush) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "push torso at 1 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(),
            R"(t.fall:2:1: error: incomplete 'push': missing 'force (fx, fy, fz) N' and 'for D s'
  push torso at 1 s
  ^~~~
  hint: syntax: push BODY [at (x, y, z) m] force (fx, fy, fz) N [in body|world] at T s for D s
)");
}

TEST(SyntaxDiagnostic, BadSwitch) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "controller landing maybe\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:20: error: expected 'on' or 'off', got 'maybe'
  controller landing maybe
                     ^~~~~
)");
}

TEST(SyntaxDiagnostic, UnknownChoiceDidYouMeanAndList) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 3 s integrator rk4\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:25: error: unknown integrator 'rk4'
  simulate 3 s integrator rk4
                          ^~~
  hint: did you mean 'rk3'? integrators: semi_explicit_euler2, rk_merson, rk3, verlet, semi_explicit_euler
)");
}

TEST(SyntaxDiagnostic, UnknownDetectionRule) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "controller detect tlt > 15 deg\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:19: error: unknown detection rule 'tlt'
  controller detect tlt > 15 deg
                    ^~~
  hint: did you mean 'tilt'? detection rules: tilt, com, capture, freefall
)");
}

TEST(SyntaxDiagnostic, WrongDimension) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 3 m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:12: error: expected a duration (ms, s), got 'm'
  simulate 3 m
             ^
  hint: 'm' is a length
)");
}

TEST(SyntaxDiagnostic, MissingUnitAtEndOfLine) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 3\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:10: error: missing unit after '3': expected a duration (ms, s)
  simulate 3
           ^
)");
}

TEST(SyntaxDiagnostic, MissingUnitBeforeAKeyword) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 3 accuracy 1e-3\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:10: error: missing unit after '3': expected a duration (ms, s)
  simulate 3 accuracy 1e-3
           ^
)");
}

TEST(SyntaxDiagnostic, NotANumber) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "push torso force (1, 0, 0) N at fast for 0.1 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:33: error: expected a duration (ms, s), got 'fast'
  push torso force (1, 0, 0) N at fast for 0.1 s
                                  ^~~~
)");
}

TEST(SyntaxDiagnostic, PlainNumberGivenAUnit) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "ground friction 0.5 N\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:21: error: friction takes no unit, got 'N'
  ground friction 0.5 N
                      ^
)");
}

TEST(SyntaxDiagnostic, UnknownUnitGluedToTheNumber) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 3sec\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:11: error: expected a duration (ms, s), got 'sec'
  simulate 3sec
            ^~~
)");
}

TEST(SyntaxDiagnostic, VectorMissingItsUnit) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "box b size (1, 1, 1) at (2, 0) m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(),
            R"(t.fall:2:12: error: missing unit after '(1, 1, 1)': expected a length (mm, cm, m)
  box b size (1, 1, 1) at (2, 0) m
             ^~~~~~~~~
)");
}

TEST(SyntaxDiagnostic, NumberOutOfRange) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 1e999 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:10: error: number '1e999' is out of range
  simulate 1e999 s
           ^~~~~
)");
}
}  // namespace
}  // namespace ukemi
