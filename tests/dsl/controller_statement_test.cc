// One test per clause of the `controller` statement: it parses and fills the right
// ControllerSpec fields, in SI (docs/scenario-language.md, "controller").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/dsl/dsl_test_util.h"

namespace ukemi {
namespace {

using dsl_test::MustParse;
constexpr double kDeg = std::numbers::pi / 180;

TEST(Controller, StrategyAndPeriod) {
  const Scenario s = MustParse("controller stiff period 2 ms\n");
  EXPECT_EQ(s.controller.strategy, "stiff");
  EXPECT_DOUBLE_EQ(s.controller.period_s, 0.002);
  EXPECT_DOUBLE_EQ(s.world.sim.control_period_s, 0.002);
  EXPECT_EQ(s.controller.where.line, 2);
  EXPECT_EQ(s.controller.where.column, 12);
}

TEST(Controller, DetectTiltOrCom) {
  EXPECT_NEAR(MustParse("controller detect tilt > 20 deg\n").controller.detect_threshold, 20 * kDeg,
              1e-15);
  const ControllerSpec c = MustParse("controller detect com > 3 cm\n").controller;
  EXPECT_EQ(c.detect_rule, "com");
  EXPECT_DOUBLE_EQ(c.detect_threshold, 0.03);
}

TEST(Controller, DetectCaptureAndFreefall) {
  const ControllerSpec c = MustParse("controller detect capture > 2 cm\n").controller;
  EXPECT_EQ(c.detect_rule, "capture");
  EXPECT_DOUBLE_EQ(c.detect_threshold, 0.02);
  const ControllerSpec f = MustParse("controller detect freefall < 0.5 g\n").controller;
  EXPECT_EQ(f.detect_rule, "freefall");
  EXPECT_NEAR(f.detect_threshold, 0.5 * 9.80665, 1e-9);
  // Without a threshold: 0.3 g of the default gravity.
  const ControllerSpec d = MustParse("controller detect freefall\n").controller;
  EXPECT_EQ(d.detect_rule, "freefall");
  EXPECT_NEAR(d.detect_threshold, 0.3 * 9.81, 1e-12);
}

TEST(Controller, QpBackend) {
  EXPECT_EQ(MustParse("controller stiff\n").controller.qp_backend, "goldfarb_idnani");
  EXPECT_EQ(MustParse("controller stiff qp alglib\n").controller.qp_backend, "alglib");
}

TEST(Controller, LandingWeightsMpcAnticipation) {
  const ControllerSpec c =
      MustParse(
          "controller landing off weight posture 0.1 weight com 10 mpc horizon 20 step 10 ms "
          "mpc replan 3 mpc threads 1 anticipation off\n")
          .controller;
  EXPECT_FALSE(c.landing_search);
  EXPECT_EQ(c.task_weights.at("posture"), 0.1);
  EXPECT_EQ(c.task_weights.at("com"), 10);
  EXPECT_EQ(c.mpc_horizon, 20);
  EXPECT_DOUBLE_EQ(c.mpc_step_s, 0.01);
  EXPECT_EQ(c.mpc_replan_ticks, 3);
  EXPECT_EQ(c.mpc_threads, 1);
  EXPECT_EQ(MustParse("controller stiff\n").controller.mpc_threads, 4);
  EXPECT_FALSE(c.impact_anticipation);
  EXPECT_DOUBLE_EQ(MustParse("controller mpc step 20 ms\n").controller.mpc_step_s, 0.02);
}

TEST(Controller, LimitsHorizon) {
  EXPECT_DOUBLE_EQ(
      MustParse("controller adaptive limits horizon 50 ms\n").controller.limit_horizon_s, 0.05);
  EXPECT_EQ(MustParse("controller adaptive\n").controller.limit_horizon_s, 0);
  EXPECT_EQ(MustParse("controller adaptive limits horizon 0 s\n").controller.limit_horizon_s, 0);
}

TEST(Controller, Stiffness) {
  const ControllerSpec c =
      MustParse(
          "controller stiff stiffness hand_position 300 weight com 10 stiffness posture 50 "
          "stiffness posture 60\n")
          .controller;
  EXPECT_EQ(c.task_stiffness.size(), 2u);
  EXPECT_EQ(c.task_stiffness.at("hand_position"), 300);
  EXPECT_EQ(c.task_stiffness.at("posture"), 60);  // The last one holds.
  EXPECT_EQ(c.task_weights.size(), 1u);           // Weights and stiffnesses kept apart.
  EXPECT_EQ(c.task_weights.at("com"), 10);
  // Where each is written, for the run's diagnostic of a task the strategy lacks.
  EXPECT_EQ(c.stiffness_clauses.at("posture").where.line, 2);
  EXPECT_EQ(c.stiffness_clauses.at("posture").where.column, 91);
  EXPECT_EQ(c.stiffness_clauses.at("posture").where.length, 10);  // "posture 60"
  EXPECT_EQ(c.weight_clauses.at("com").where.column, 53);
  EXPECT_EQ(c.weight_clauses.count("posture"), 0u);
  EXPECT_NE(c.weight_clauses.at("com").source_line.find("weight com 10"), std::string::npos);
  EXPECT_TRUE(MustParse("controller stiff\n").controller.task_stiffness.empty());
}

TEST(Controller, PullUp) {
  EXPECT_DOUBLE_EQ(MustParse("controller stiff pull up 0.2 m\n").controller.pull_up_m, 0.2);
  EXPECT_DOUBLE_EQ(MustParse("controller stiff pull up 15 cm\n").controller.pull_up_m, 0.15);
  EXPECT_EQ(MustParse("controller stiff\n").controller.pull_up_m, 0);
}

TEST(Controller, GainRate) {
  EXPECT_EQ(MustParse("controller adaptive gain rate 1e-3\n").controller.gain_rate_weight, 1e-3);
  EXPECT_EQ(MustParse("controller adaptive\n").controller.gain_rate_weight, 0);
  EXPECT_TRUE(MustParse("controller adaptive limits stiff on\n").controller.limit_stiff);
  EXPECT_FALSE(MustParse("controller adaptive limits stiff off\n").controller.limit_stiff);
  EXPECT_FALSE(MustParse("controller adaptive\n").controller.limit_stiff);
  EXPECT_TRUE(MustParse("controller stiff limits brake on\n").controller.limit_brake);
  EXPECT_FALSE(MustParse("controller stiff limits brake off\n").controller.limit_brake);
  EXPECT_TRUE(MustParse("controller stiff contacts relax on\n").controller.contacts_relax);
  EXPECT_FALSE(MustParse("controller stiff contacts relax off\n").controller.contacts_relax);
  EXPECT_FALSE(MustParse("controller stiff\n").controller.contacts_relax);
  EXPECT_TRUE(MustParse("controller adaptive gains monotone on\n").controller.gains_monotone);
  EXPECT_FALSE(MustParse("controller adaptive gains monotone off\n").controller.gains_monotone);
  EXPECT_FALSE(MustParse("controller adaptive\n").controller.gains_monotone);
  EXPECT_TRUE(MustParse("controller adaptive gains servo on\n").controller.gains_servo);
  EXPECT_FALSE(MustParse("controller adaptive gains servo off\n").controller.gains_servo);
  EXPECT_FALSE(MustParse("controller adaptive\n").controller.gains_servo);
  EXPECT_FALSE(MustParse("controller stiff\n").controller.limit_brake);
}

TEST(Controller, External) {
  const ControllerSpec c = MustParse("controller external crouch_on_tilt period 2 ms\n").controller;
  EXPECT_EQ(c.strategy, "external");
  EXPECT_EQ(c.external, "crouch_on_tilt");
  EXPECT_DOUBLE_EQ(c.period_s, 0.002);
  EXPECT_EQ(c.external_where.line, 2);
  EXPECT_EQ(c.external_where.column, 21);
  EXPECT_EQ(c.external_source_line, "controller external crouch_on_tilt period 2 ms");
}

TEST(Controller, LaterStrategyReplacesExternal) {
  const ControllerSpec c = MustParse("controller external mine\ncontroller stiff\n").controller;
  EXPECT_EQ(c.strategy, "stiff");
  EXPECT_EQ(c.external, "");
  const ControllerSpec e = MustParse("controller stiff\ncontroller external mine\n").controller;
  EXPECT_EQ(e.strategy, "external");
  EXPECT_EQ(e.external, "mine");
}

TEST(Controller, DefaultsAreNone) {
  const Scenario s = MustParse("");
  EXPECT_EQ(s.controller.strategy, "none");
  EXPECT_EQ(s.controller.period_s, 0.005);
}

}  // namespace
}  // namespace ukemi
