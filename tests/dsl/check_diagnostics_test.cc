// Exact diagnostics of the semantic checks: ranges, the timeline, surfaces, the strategy and
// what it provides, several errors in one run (docs/scenario-language.md §7, §8).
#include <gtest/gtest.h>

#include "controller/strategies.h"
#include "dsl/suggest.h"
#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

using dsl_test::kRobotLine;

/// The known-strategy list of this build, as hints print it.
std::string Known() { return JoinNames(KnownStrategies()); }

/// The hint of "expectation needs fall detection", which depends on this build's strategies.
std::string FallDetectionHint() {
  std::vector<std::string> detecting;
  for (const std::string& s : KnownStrategies())
    if (StrategyDetectsFalls(s)) detecting.push_back(s);
  return detecting.empty() ? "no strategy in this build detects falls"
                           : "strategies that detect falls: " + JoinNames(detecting);
}

TEST(CheckDiagnostic, StrategyAndExternal) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "controller stiff external mine\n");
  EXPECT_FALSE(p.scenario);
  EXPECT_EQ(p.text(), R"(t.fall:2:18: error: a controller is either a strategy or 'external NAME', not both
  controller stiff external mine
                   ^~~~~~~~
  hint: drop 'stiff' or the external clause
)");
}

TEST(CheckDiagnostic, ExternalWithoutName) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "controller external\n");
  EXPECT_FALSE(p.scenario);
  EXPECT_EQ(p.text(), R"(t.fall:2:20: error: expected a name, got end of line
  controller external
                     ^
)");
}

TEST(CheckDiagnostic, NegativeDuration) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate -1 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:10: error: the simulation duration must be positive, got '-1 s'
  simulate -1 s
           ^~~~
)");
}

TEST(CheckDiagnostic, ZeroPushDuration) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "push torso force (1, 0, 0) N at 1 s for 0 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:41: error: the push duration must be positive, got '0 s'
  push torso force (1, 0, 0) N at 1 s for 0 s
                                          ^~~
)");
}

TEST(CheckDiagnostic, NegativeFriction) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "ground friction -0.2\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:17: error: friction must not be negative, got '-0.2'
  ground friction -0.2
                  ^~~~
)");
}

TEST(CheckDiagnostic, NonPositiveBoxSize) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "box b size (1, 0, 1) m at (2, 0) m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:12: error: a box size must be positive, got '(1, 0, 1) m'
  box b size (1, 0, 1) m at (2, 0) m
             ^~~~~~~~~~~
)");
}

TEST(CheckDiagnostic, PushEndsAfterTheEnd) {
  const dsl_test::Parsed p = dsl_test::Parse(
      kRobotLine + "simulate 1 s\npush torso force (1, 0, 0) N at 0.9 s for 200 ms\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:3:43: error: push ends at 1.1 s, after the simulation ends (1 s)
  push torso force (1, 0, 0) N at 0.9 s for 200 ms
                                            ^~~~~~
  hint: shorten or move the push, or lengthen 'simulate'
)");
}

TEST(CheckDiagnostic, PushStartsAfterTheEnd) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "simulate 1 s\npush torso force (1, 0, 0) N at 2 s for 0.1 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:3:33: error: push starts at 2 s, after the simulation ends (1 s)
  push torso force (1, 0, 0) N at 2 s for 0.1 s
                                  ^~~
  hint: move it, or lengthen 'simulate'
)");
}

TEST(CheckDiagnostic, ImpulseAfterTheEnd) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "impulse R_hand velocity (0, 0, -5) m/s at 3.5 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:43: error: impulse at 3.5 s comes after the simulation ends (3 s)
  impulse R_hand velocity (0, 0, -5) m/s at 3.5 s
                                            ^~~~~
  hint: move it, or lengthen 'simulate'
)");
}

TEST(CheckDiagnostic, ExpectationAfterTheEnd) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "simulate 2 s\nexpect at rest by 5 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:3:19: error: expectation time 5 s is after the simulation ends (2 s)
  expect at rest by 5 s
                    ^~~
  hint: lengthen 'simulate' or ask for an earlier time
)");
}

TEST(CheckDiagnostic, EmptyInterval) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "expect first impact within [0.46 s, 0.44 s]\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(
      p.text(),
      R"(t.fall:2:37: error: the interval is empty: its upper bound '0.44 s' is below its lower bound '0.46 s'
  expect first impact within [0.46 s, 0.44 s]
                                      ^~~~~~
)");
}

TEST(CheckDiagnostic, IntervalEndsAfterTheEnd) {
  // Only the lower bound was checked: [0.1 s, 5 s] of a 0.3 s run claimed times never simulated.
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "simulate 0.3 s\nexpect first impact within [0.1 s, 5 s]\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(),
            R"(t.fall:3:36: error: the interval ends at 5 s, after the simulation ends (0.3 s)
  expect first impact within [0.1 s, 5 s]
                                     ^~~
  hint: end it by 0.3 s, or lengthen 'simulate'
)");
}

TEST(CheckDiagnostic, IntervalAfterTheEndIsOneError) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "simulate 1 s\nexpect first impact within [2 s, 3 s]\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:3:29: error: expectation time 2 s is after the simulation ends (1 s)
  expect first impact within [2 s, 3 s]
                              ^~~
  hint: lengthen 'simulate' or ask for an earlier time
)");
}

TEST(CheckDiagnostic, IntervalUpToTheEndPasses) {
  EXPECT_EQ(
      dsl_test::Errors(kRobotLine + "simulate 1 s\nexpect first impact within [0.1 s, 1 s]\n"), "");
  // A --set duration that shortens the run makes the interval an error, at its line.
  ParseOptions o = dsl_test::Options();
  o.overrides = {{"duration", "0.5 s"}};
  EXPECT_NE(dsl_test::Errors(kRobotLine + "expect first impact within [0.1 s, 1 s]\n", o)
                .find("t.fall:2:36: error: the interval ends at 1 s, after the simulation ends "
                      "(0.5 s)"),
            std::string::npos);
}

TEST(CheckDiagnostic, RecordPeriodLongerThanTheRun) {
  // Recorded only t = 0: "simulated 0 s", an IMU peak of 1e-16 m/s^2, every expectation passed.
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "simulate 0.3 s record every 1 s\nsimulate accuracy 1e-4\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(
      p.text(),
      R"(t.fall:2:29: error: recording every 1 s is longer than the simulation (0.3 s): only t = 0 would be recorded
  simulate 0.3 s record every 1 s
                              ^~~
  hint: record more often (the default is every 1 ms), or lengthen 'simulate'
)");
  // Only the period that applies counts, and a period of the whole run still records its end.
  EXPECT_EQ(dsl_test::Errors(kRobotLine +
                             "simulate record every 1 s\nsimulate 0.3 s record every 1 ms\n"),
            "");
  EXPECT_EQ(dsl_test::Errors(kRobotLine + "simulate 0.3 s record every 0.3 s\n"), "");
}

TEST(CheckDiagnostic, ZeroNormal) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "plane p point (0, 0, 0) m normal (0, 0, 0)\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:34: error: a normal must not be zero, got '(0, 0, 0)'
  plane p point (0, 0, 0) m normal (0, 0, 0)
                                   ^~~~~~~~~
)");
}

TEST(CheckDiagnostic, VerticalWallNormal) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "wall w at (1, 0) m normal (0, 0, 1)\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:27: error: a wall's normal must not be vertical, got '(0, 0, 1)'
  wall w at (1, 0) m normal (0, 0, 1)
                            ^~~~~~~~~
  hint: use 'plane' or 'box' for a floor or a ceiling
)");
}

TEST(CheckDiagnostic, WallTiltOutOfRange) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "wall w at (1, 0) m normal (-1, 0, 0) tilt 95 deg\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(),
            R"(t.fall:2:43: error: the wall tilt must be between -90 and 90 deg, got '95 deg'
  wall w at (1, 0) m normal (-1, 0, 0) tilt 95 deg
                                            ^~~~~~
)");
}

TEST(CheckDiagnostic, DynamicFrictionAboveStatic) {
  const dsl_test::Parsed p = dsl_test::Parse(
      kRobotLine + "box b size (1, 1, 1) m at (2, 0) m static friction 0.5 dynamic friction 0.6\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:1: error: dynamic friction (0.6) is above static friction (0.5)
  box b size (1, 1, 1) m at (2, 0) m static friction 0.5 dynamic friction 0.6
  ^~~
  hint: dynamic friction must not exceed static friction
)");
}

TEST(CheckDiagnostic, UnknownStrategyDidYouMean) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "controller stif\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:12: error: unknown strategy 'stif'
  controller stif
             ^~~~
  hint: did you mean 'stiff'? known strategies: )" +
                          Known() + R"(
)");
}

TEST(CheckDiagnostic, UnknownStrategyListsKnownOnes) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "controller zigzag\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:12: error: unknown strategy 'zigzag'
  controller zigzag
             ^~~~~~
  hint: known strategies: )" +
                          Known() + R"(
)");
}

TEST(CheckDiagnostic, ExpectationNeedsFallDetection) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "controller none\nexpect no fall detected\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(
      p.text(),
      R"(t.fall:3:8: error: expectation needs fall detection, which strategy 'none' does not provide
  expect no fall detected
         ^~~~~~~~~~~~~~~~
  hint: )" +
          FallDetectionHint() + R"(
)");
}

TEST(CheckDiagnostic, DuplicateSurfaceName) {
  const dsl_test::Parsed p = dsl_test::Parse(
      kRobotLine + "box a size (1, 1, 1) m at (2, 0) m\nbox a size (1, 1, 1) m at (4, 0) m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:3:5: error: duplicate surface name 'a'
  box a size (1, 1, 1) m at (4, 0) m
      ^
t.fall:2:5: note: 'a' first defined here
  box a size (1, 1, 1) m at (2, 0) m
      ^
)");
}

TEST(CheckDiagnostic, GroundIsReserved) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine + "box ground size (1, 1, 1) m at (2, 0) m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:5: error: the surface name 'ground' is taken by the ground
  box ground size (1, 1, 1) m at (2, 0) m
      ^~~~~~
)");
}

TEST(CheckDiagnostic, OverlappingBoxesWarn) {
  const dsl_test::Parsed p = dsl_test::Parse(
      kRobotLine +
      "box a size (1, 1, 1) m at (2, 0) m\ntable t size (1, 1) m height 0.7 m at (2.5, 0) m\n");
  EXPECT_TRUE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:3:7: warning: table 't' overlaps box 'a' by 0.5 m
  table t size (1, 1) m height 0.7 m at (2.5, 0) m
        ^
  hint: surfaces welded to the world do not push each other apart; check 'at' and 'size'
)");
}

TEST(CheckDiagnostic, NoRobot) {
  const dsl_test::Parsed p = dsl_test::Parse("simulate 3 s\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall: error: no robot in the scenario
  hint: add a line 'robot "FILE.urdf"'
)");
}

TEST(CheckDiagnostic, JointSetsNothing) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "joint R_KNEE_P\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:1: error: 'joint R_KNEE_P' sets nothing
  joint R_KNEE_P
  ^~~~~
  hint: syntax: joint NAME [= 30 deg] [velocity 1 rad/s] [gains K 400 B 20] [armature 0.1 kg*m^2]
)");
}

TEST(CheckDiagnostic, SeveralErrorsInOneRun) {
  const dsl_test::Parsed p =
      dsl_test::Parse(kRobotLine +
                      "simulate 3 m\nground friction -1\npussh torso\nexpect imu peak < 8\nbox b "
                      "size (1, 1) m at (0, 0) m\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:12: error: expected a duration (ms, s), got 'm'
  simulate 3 m
             ^
  hint: 'm' is a length
t.fall:3:17: error: friction must not be negative, got '-1'
  ground friction -1
                  ^~
t.fall:4:1: error: unknown statement 'pussh'
  pussh torso
  ^~~~~
  hint: did you mean 'push'?
t.fall:5:19: error: missing unit after '8': expected an acceleration (g, m/s^2)
  expect imu peak < 8
                    ^
t.fall:6:12: error: expected 3 components (x, y, z), got 2
  box b size (1, 1) m at (0, 0) m
             ^~~~~~
)");
}
TEST(CheckDiagnostic, TaskStiffnessMustBePositive) {
  const dsl_test::Parsed p = dsl_test::Parse(kRobotLine + "controller stiff stiffness posture 0\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(), R"(t.fall:2:28: error: a task stiffness must be positive, got 'posture 0'
  controller stiff stiffness posture 0
                             ^~~~~~~~~
)");
}
TEST(CheckDiagnostic, NegativeDetectionThresholdAndGains) {
  const dsl_test::Parsed p = dsl_test::Parse(
      kRobotLine + "controller detect tilt > -5 deg\njoint R_KNEE_P gains K -1 B 2\n");
  EXPECT_FALSE(p.scenario.has_value());
  EXPECT_EQ(p.text(),
            R"(t.fall:2:19: error: the detection threshold must be positive, got 'tilt > -5 deg'
  controller detect tilt > -5 deg
                    ^~~~~~~~~~~~~
t.fall:3:22: error: the joint gains must not be negative, got 'K -1 B 2'
  joint R_KNEE_P gains K -1 B 2
                       ^~~~~~~~
)");
}

}  // namespace
}  // namespace ukemi
