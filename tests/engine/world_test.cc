// Whole-robot oracles: standing still, momentum from a push, joint stops, drops of hrp4like and
// JVRC-1.
#include "engine/world/world.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "engine/model/robot_model.h"
#include "engine/robot/urdf_loader.h"
#include "tests/common/world_fixtures.h"

namespace ukemi {
namespace {

WorldSpec StandingSpec(const RobotDescription& robot, const std::string& posture_file) {
  WorldSpec spec;
  spec.surfaces.push_back(test::Ground());
  spec.robot.posture = LoadPosture(posture_file, robot);
  return spec;
}

TEST(World, Hrp4likeStandsFiveSecondsInHalfSitting) {
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  WorldSpec spec = StandingSpec(robot, test::SourceDir() + "/robots/hrp4like/half_sitting.txt");
  spec.sim.duration_s = 5.0;
  World world(robot, spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  double drift = 0;
  for (const auto& X : rec.base) drift = std::max(drift, (X.p - rec.base.front().p).norm());
  EXPECT_LT(drift, 0.005);
  EXPECT_TRUE(rec.stop_hits.empty()) << (rec.stop_hits.empty() ? "" : rec.stop_hits.front().joint);
  for (size_t k = 0; k < rec.t.size(); ++k) {
    if (rec.t[k] > 1.0) {
      ASSERT_NEAR(rec.imu_specific_force[k].norm(), 9.81, 0.0981) << rec.t[k];
    }
  }
}

TEST(World, PushChangesLinearMomentumByForceTimesDuration) {
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  WorldSpec spec;  // No ground, no gravity: only the push acts.
  spec.sim.gravity = 0;
  spec.sim.duration_s = 0.4;
  PushSpec push;
  push.body = "torso";
  push.point = Eigen::Vector3d(-0.1, 0, 0.2);
  push.force = Eigen::Vector3d(100, 0, 0);
  push.start_s = 0.1;
  push.duration_s = 0.2;
  spec.pushes.push_back(push);
  World world(robot, spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  const Eigen::Vector3d dp = rec.linear_momentum.back() - rec.linear_momentum.front();
  EXPECT_NEAR(dp.x(), 20.0, 0.02 * 20.0);
  EXPECT_NEAR(dp.y(), 0.0, 0.02);
  EXPECT_NEAR(dp.z(), 0.0, 0.02);
}

/// Commands one joint far past its upper limit with stiff gains.
class PastTheLimit : public ControlHook {
 public:
  explicit PastTheLimit(size_t joint) : joint_(joint) {}
  void Tick(const SensorReadings&, const RobotModel&, ServoCommand& cmd) override {
    cmd.q_ref(static_cast<Eigen::Index>(joint_)) = 4.0;
  }

 private:
  size_t joint_;
};

TEST(World, JointCommandedPastItsLimitIsHeldAtTheStopAndRecorded) {
  const RobotDescription robot = LoadUrdf(test::SourceDir() + "/robots/pendulum_2dof/pendulum_2dof.urdf");
  WorldSpec spec;
  spec.robot.posture = {{"J0", 1.0}, {"J1", 1.0}};
  spec.robot.ground_clearance.reset();
  spec.sim.duration_s = 2.0;
  World world(robot, spec);
  PastTheLimit hook(1);
  const Recording rec = world.Run(&hook);
  ASSERT_TRUE(rec.complete) << rec.failure;
  ASSERT_FALSE(rec.stop_hits.empty());
  EXPECT_EQ(rec.stop_hits.front().joint, "J1");
  EXPECT_TRUE(rec.stop_hits.front().upper);
  const double upper = 7 * M_PI / 8;
  const double q_end = rec.q[(rec.num_samples() - 1) * rec.nj() + 1];
  EXPECT_GT(q_end, upper);                   // Pressed into the stop...
  EXPECT_LT(q_end, upper + 2 * M_PI / 180);  // ...and held within 2° of it.
  EXPECT_NEAR(rec.tau[(rec.num_samples() - 1) * rec.nj() + 1], 60.0, 1e-9);  // Saturated servo.
}

TEST(World, Hrp4likeDroppedFromOneMetreLandsOnItsSoles) {
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  WorldSpec spec = StandingSpec(robot, test::SourceDir() + "/robots/hrp4like/half_sitting.txt");
  spec.robot.ground_clearance = 1.0;
  spec.sim.duration_s = 1.0;
  World world(robot, spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  ASSERT_FALSE(rec.first_contacts.empty());
  const FirstContact& first = rec.first_contacts.front();
  EXPECT_FALSE(first.at_start);
  EXPECT_NEAR(first.time_s, 0.4515, 0.003);
  EXPECT_TRUE(first.body == "R_foot" || first.body == "L_foot") << first.body;
  // The impact shows in the IMU: far above 1 g right after touching down.
  double peak = 0;
  for (size_t k = 0; k < rec.t.size(); ++k)
    if (rec.t[k] > first.time_s) peak = std::max(peak, rec.imu_specific_force[k].norm());
  EXPECT_GT(peak, 3 * 9.81);
}

TEST(World, Jvrc1StandsInHalfSittingAndSurvivesADrop) {
  const RobotDescription robot = LoadUrdf(test::Jvrc1Urdf());
  WorldSpec spec = StandingSpec(robot, test::SharedDir() + "/robots/jvrc1/half_sitting.txt");
  spec.robot.imu_frame = "gsensor";
  spec.sim.duration_s = 2.0;
  {
    World world(robot, spec);
    const Recording rec = world.Run(nullptr);
    ASSERT_TRUE(rec.complete) << rec.failure;
    // Placed on its soles (the base tilted 0.59° so that the support plane is level), JVRC-1
    // still settles back ≈2 cm and ≈1.1° as its servos (every joint 100 N·m, K = 2000 N·m/rad,
    // for 62 kg) sag under the load (knee +0.013 rad) and the contact spheres sink 3–6 mm
    // (docs/engine.md, JVRC-1 standing): it must stay upright (< 3°), not walk away (< 3 cm)
    // and not sink (< 2 cm).
    for (size_t k = 0; k < rec.t.size(); ++k) {
      ASSERT_GT(rec.base[k].R(2, 2), std::cos(3 * M_PI / 180)) << rec.t[k];
      ASSERT_LT((rec.base[k].p - rec.base.front().p).head<2>().norm(), 0.03) << rec.t[k];
      ASSERT_GT(rec.base[k].p.z(), rec.base.front().p.z() - 0.02) << rec.t[k];
    }
    EXPECT_TRUE(rec.stop_hits.empty());
    EXPECT_NEAR(rec.imu_specific_force.back().norm(), 9.81, 0.1);
  }
  spec.robot.ground_clearance = 1.0;
  spec.sim.duration_s = 0.8;
  World world(robot, spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  ASSERT_FALSE(rec.first_contacts.empty());
  EXPECT_NEAR(rec.first_contacts.front().time_s, 0.4515, 0.003);
}

/// Records the tip's velocity at every tick.
class TipVelocity : public ControlHook {
 public:
  void Tick(const SensorReadings& in, const RobotModel& m, ServoCommand&) override {
    t.push_back(in.t);
    v.push_back(m.PointJacobian("tip", Eigen::Vector3d::Zero()) * m.generalized_velocity());
  }
  std::vector<double> t;
  std::vector<Eigen::Vector3d> v;
};

TEST(World, ImpulseChangesThePointVelocityByDeltaV) {
  // Thesis Fig. 3.10: at t = 0.5 s the pendulum's tip gets −5 m/s along z (reachable: the tip
  // moves in the x–z plane), and nothing along y (unreachable: least-squares, not NaN).
  const RobotDescription robot = LoadUrdf(test::SourceDir() + "/robots/pendulum_2dof/pendulum_2dof.urdf");
  WorldSpec spec;
  spec.robot.posture = {{"J0", 1.0}, {"J1", 1.0}};
  spec.robot.ground_clearance.reset();
  spec.sim.duration_s = 0.6;
  spec.sim.control_period_s = 0.0001;
  ImpulseSpec imp;
  imp.body = "tip";
  imp.delta_v = Eigen::Vector3d(0, 1.0, -5.0);
  imp.time_s = 0.5;
  spec.impulses.push_back(imp);
  World world(robot, spec);
  TipVelocity hook;
  const Recording rec = world.Run(&hook);
  ASSERT_TRUE(rec.complete) << rec.failure;
  size_t k = 0;
  while (hook.t[k] < 0.5 - 1e-9) ++k;  // The tick at 0.5 s sees the velocity before the impulse.
  const Eigen::Vector3d dv = hook.v[k + 1] - hook.v[k];
  EXPECT_NEAR(dv.z(), -5.0, 0.05);
  EXPECT_NEAR(dv.x(), 0.0, 0.05);
  EXPECT_NEAR(dv.y(), 0.0, 1e-9);
}

/// A broken controller: a NaN gain makes the servo torque, then the state, non-finite.
class NanGain : public ControlHook {
 public:
  void Tick(const SensorReadings& in, const RobotModel&, ServoCommand& cmd) override {
    if (in.t >= 0.1) cmd.K(0) = std::nan("");
  }
};

TEST(World, DivergenceStopsTheRunWithTheTimeAndTheCause) {
  const RobotDescription robot = LoadUrdf(test::SourceDir() + "/robots/pendulum_2dof/pendulum_2dof.urdf");
  WorldSpec spec;
  spec.robot.ground_clearance.reset();
  spec.sim.duration_s = 1.0;
  World world(robot, spec);
  NanGain hook;
  const Recording rec = world.Run(&hook);
  EXPECT_FALSE(rec.complete);
  EXPECT_EQ(rec.failure, "runtime failure at t = 0.100 s: the controller's command for joint 'J0' is not finite (K = nan)");
  EXPECT_LT(rec.t.back(), 0.11);
  for (const auto& c : rec.com) EXPECT_TRUE(c.allFinite());  // No NaN in what was recorded.
}

}  // namespace
}  // namespace ukemi

namespace ukemi {
namespace {

/// A controller that stalls: each tick takes 20 ms of wall time.
class StallingHook : public ControlHook {
 public:
  void Tick(const SensorReadings&, const RobotModel&, ServoCommand&) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
};

TEST(World, WatchdogEndsAStalledRunAndNamesTheSlowestPart) {
  const RobotDescription robot = LoadUrdf(test::Hrp4likeUrdf());
  WorldSpec spec = StandingSpec(robot, test::SourceDir() + "/robots/hrp4like/half_sitting.txt");
  spec.sim.duration_s = 3.0;  // 600 ticks of 20 ms: 12 s of wall time without the watchdog.
  spec.sim.wall_timeout_s = 0.3;
  World world(robot, spec);
  StallingHook stall;
  const Recording rec = world.Run(&stall);
  EXPECT_FALSE(rec.complete);
  EXPECT_NE(rec.failure.find("watchdog: still running after 0.3 s of wall time"), std::string::npos)
      << rec.failure;
  EXPECT_NE(rec.failure.find("s simulated; the slowest part was the controller"), std::string::npos)
      << rec.failure;
  ASSERT_FALSE(rec.t.empty());
  EXPECT_LT(rec.t.back(), 1.0);  // Stopped long before the end.
}

TEST(World, NoWatchdogByDefault) { EXPECT_EQ(WorldSpec{}.sim.wall_timeout_s, 0.0); }

}  // namespace
}  // namespace ukemi
