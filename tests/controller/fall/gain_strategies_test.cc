// The post-impact gain strategies (thesis §2.4, §3.3) on hrp4like dropped 1 m onto its feet
// (scenes/drop_1m.fall, shortened): what each does to the landing legs' servo gains, and when.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ukemi/ukemi.h"

namespace ukemi {
namespace {

struct DropRun {
  RunResult r;
  size_t nj = 0;
  int knee = -1, chest = -1;
  double first_impact = -1;  ///< The first "impact" event [s].
  double K(size_t sample, int j) const {
    return r.recording.K[sample * nj + static_cast<size_t>(j)];
  }
  double B(size_t sample, int j) const {
    return r.recording.B[sample * nj + static_cast<size_t>(j)];
  }
  size_t SampleAt(double t) const {
    const auto& ts = r.recording.t;
    return static_cast<size_t>(std::lower_bound(ts.begin(), ts.end(), t - 1e-9) - ts.begin());
  }
};

DropRun Drop(const std::string& strategy, const std::string& scene = "drop_1m",
             const std::string& duration = "0.8 s") {
  LoadOptions o;
  o.strategy = strategy;
  o.sets = {"duration=" + duration};
  DropRun run;
  run.r = Simulate(LoadScene(UKEMI_SOURCE_DIR "/scenes/" + scene + ".fall", o));
  const auto& names = run.r.recording.joint_names;
  run.nj = names.size();
  run.knee = static_cast<int>(std::find(names.begin(), names.end(), "R_KNEE_P") - names.begin());
  if (run.knee == static_cast<int>(names.size())) run.knee = 1;  // The pendulum's J1.
  run.chest = static_cast<int>(std::find(names.begin(), names.end(), "CHEST_P") - names.begin());
  for (const auto& e : run.r.recording.controller.events)
    if (e.what.rfind("impact", 0) == 0 && e.what.find("Def. 1") == std::string::npos &&
        e.what.find("Eq. 2.1") == std::string::npos) {
      run.first_impact = e.time_s;
      break;
    }
  return run;
}

bool HasEvent(const DropRun& run, const std::string& text) {
  for (const auto& e : run.r.recording.controller.events)
    if (e.what.find(text) != std::string::npos) return true;
  return false;
}

TEST(GainStrategies, StiffKeepsTheDefaultGains) {
  const DropRun s = Drop("stiff");
  ASSERT_TRUE(s.r.simulated) << s.r.messages;
  ASSERT_GT(s.first_impact, 0.4);
  const double K0 = s.K(0, s.knee);
  EXPECT_GT(K0, 100);
  for (size_t i = 0; i < s.r.recording.t.size(); ++i) EXPECT_EQ(s.K(i, s.knee), K0);
}

TEST(GainStrategies, OneShotAndZeroChangeTheLegsGainsBeforeTheImpact) {
  const DropRun stiff = Drop("stiff");
  for (const char* name : {"oneshot", "zero"}) {
    const DropRun g = Drop(name);
    ASSERT_TRUE(g.r.simulated) << g.r.messages;
    const double K0 = stiff.K(0, stiff.knee), B0 = stiff.B(0, stiff.knee);
    EXPECT_TRUE(HasEvent(g, std::string(name) + " gains on right_foot (impact predicted in"))
        << name << ": the gains changed before the impact, on the prediction (§3.5.1)";
    // At the first impact the right leg's knee already has the new gains...
    const size_t at = g.SampleAt(g.first_impact);
    const double k = std::string(name) == "zero" ? 0.0 : K0 / 1000;
    const double b = std::string(name) == "zero" ? 0.0 : B0 / 100;
    EXPECT_NEAR(g.K(at, g.knee), k, 1e-9) << name;
    EXPECT_NEAR(g.B(at, g.knee), b, 1e-9) << name;
    // ... and had the default ones 20 ms before (2–3 ticks of 5 ms, not earlier).
    const size_t before = g.SampleAt(g.first_impact - 0.02);
    EXPECT_EQ(g.K(before, g.knee), K0) << name;
    // The chest is not a leg joint: it keeps its gains.
    EXPECT_EQ(g.K(at, g.chest), stiff.K(0, stiff.chest)) << name;
  }
}

TEST(GainStrategies, AdaptiveSolvesItsQpAfterTheImpact) {
  const DropRun a = Drop("adaptive");
  ASSERT_TRUE(a.r.simulated) << a.r.messages;
  const DropRun s = Drop("stiff");
  // One adaptive QP per tick after the impact, beside the pre-impact QPs.
  EXPECT_GT(a.r.recording.controller.qp_solves, s.r.recording.controller.qp_solves + 40);
  EXPECT_TRUE(HasEvent(a, "adaptive gains on right_foot (impact predicted in"));
  // After the impact the knee's gains come from the QP: within Eq. 3.24's bounds, not all zero.
  double K_max = 0, B_max = 0;
  for (size_t i = a.SampleAt(a.first_impact + 0.01); i < a.r.recording.t.size(); ++i) {
    EXPECT_GE(a.K(i, a.knee), -1e-6);
    EXPECT_LE(a.K(i, a.knee), 5000 + 1e-6);
    EXPECT_GE(a.B(i, a.knee), -1e-6);
    EXPECT_LE(a.B(i, a.knee), 300 + 1e-6);
    K_max = std::max(K_max, a.K(i, a.knee));
    B_max = std::max(B_max, a.B(i, a.knee));
  }
  EXPECT_GT(K_max + B_max, 1.0);
}

TEST(GainStrategies, WithoutARobotFileOnlyThePostImpactPartRuns) {
  // The 2-DoF pendulum (§3.4): the impulse at 1 s is the impact (a joint-velocity jump).
  const DropRun z = Drop("zero", "pendulum_2dof", "3 s");
  ASSERT_TRUE(z.r.simulated) << z.r.messages;
  EXPECT_NEAR(z.first_impact, 1.0, 0.006);
  EXPECT_GT(z.K(z.SampleAt(0.99), z.knee), 100);
  EXPECT_EQ(z.K(z.SampleAt(1.02), z.knee), 0);
  const DropRun a = Drop("adaptive", "pendulum_2dof", "3 s");
  ASSERT_TRUE(a.r.simulated) << a.r.messages;
  EXPECT_GT(a.r.recording.controller.qp_solves, 100);
  EXPECT_EQ(a.r.recording.controller.qp_failures, 0);
  EXPECT_TRUE(HasEvent(a, "at rest: gains ramp back"));
  // §3.4: B jumps at the impact, K rises back afterwards.
  EXPECT_GT(a.B(a.SampleAt(1.02), a.knee), 1.0);
  EXPECT_GT(a.K(a.SampleAt(1.9), a.knee), 10 * a.K(a.SampleAt(1.02), a.knee));
}

TEST(GainStrategies, AtRestTheStandardQpResumesAndTheGainsReturnWithoutAJolt) {
  // scenes/wall_push.fall under adaptive: at rest (≈1.7 s) the adaptive QP stops, the standard
  // whole-body QP holds the rest posture and CoM (§4.4) and the gains ramp back to the default
  // set over 0.5 s (§3.5.2) keeping the servos' torque: the robot stays at rest throughout.
  const DropRun a = Drop("adaptive", "wall_push", "3 s");
  ASSERT_TRUE(a.r.simulated) << a.r.messages;
  double rest = -1;
  for (const auto& e : a.r.recording.controller.events)
    if (e.what.find("the standard QP resumes") != std::string::npos) rest = e.time_s;
  ASSERT_GT(rest, 0) << "never at rest";
  ASSERT_LT(rest, 2.3);
  const auto& rec = a.r.recording;
  const size_t r0 = a.SampleAt(rest), end = rec.t.size() - 1;
  double speed = 0, drift = 0;
  for (size_t i = r0; i <= end; ++i) {
    speed = std::max(speed, rec.com_velocity[i].norm());
    for (size_t j = 0; j < a.nj; ++j)
      drift = std::max(drift, std::abs(rec.q[i * a.nj + j] - rec.q[r0 * a.nj + j]));
  }
  EXPECT_LT(speed, 0.01) << "the CoM moved faster than the rest threshold after the switch";
  EXPECT_LT(drift, 0.01) << "a joint moved after the switch [rad]";
  // The ramp ends on the gains the servos started with.
  const size_t after = a.SampleAt(rest + 0.55);
  ASSERT_LT(after, rec.t.size());
  for (size_t j = 0; j < a.nj; ++j) {
    EXPECT_NEAR(a.K(after, static_cast<int>(j)), a.K(0, static_cast<int>(j)), 1e-9) << j;
    EXPECT_NEAR(a.B(after, static_cast<int>(j)), a.B(0, static_cast<int>(j)), 1e-9) << j;
  }
}

TEST(GainStrategies, AdaptiveMpcPlansAtTheWallAndIsTheSameOnAnyThreadCount) {
  // scenes/wall_push.fall (§4.4): the hands hit the wall at 0.84 s.
  const auto run = [](const std::string& threads) {
    LoadOptions o;
    o.strategy = "adaptive_mpc";
    o.sets = {"controller.mpc_threads=" + threads};
    return Simulate(LoadScene(UKEMI_SOURCE_DIR "/scenes/wall_push.fall", o));
  };
  const RunResult serial = run("1"), parallel = run("4");
  ASSERT_TRUE(serial.simulated) << serial.messages;
  ASSERT_TRUE(parallel.simulated) << parallel.messages;
  const ControllerLog& log = serial.recording.controller;
  bool planned = false;
  for (const auto& e : log.events) planned = planned || e.what.rfind("preview: 4 contacts", 0) == 0;
  EXPECT_TRUE(planned) << "both hands and both feet in the first plan";
  // The split of gravity is logged per contact, and the feet take most of its vertical part
  // (Fig. 4.5: all of it; the FDQP's optimum leaves the hands' share free, measured 70–100 %).
  const int feet_z[] = {log.Series("gravity_left_foot_z"), log.Series("gravity_right_foot_z")};
  const int total_z = log.Series("gravity_z");
  ASSERT_TRUE(feet_z[0] >= 0 && feet_z[1] >= 0 && total_z >= 0);
  const size_t w = log.series_names.size();
  int logged = 0;
  for (size_t i = 0; i < log.tick_t.size(); ++i) {
    const double f = log.values[i * w + static_cast<size_t>(feet_z[0])] +
                     log.values[i * w + static_cast<size_t>(feet_z[1])];
    if (std::isnan(f)) continue;
    ++logged;
    EXPECT_LT(f, 0.6 * log.values[i * w + static_cast<size_t>(total_z)]) << log.tick_t[i];
  }
  EXPECT_GT(logged, 50);
  // The threads change nothing (Fig. 4.3's parallel preview, made deterministic).
  EXPECT_EQ(serial.recording.q, parallel.recording.q);
  EXPECT_EQ(serial.recording.K, parallel.recording.K);
}

// A contact belongs to the limb whose chain holds the contact's body (FallController::LimbOf):
// in side_fall the left foot steps down at 0.98 s on its inner edge, nearer the right sole's
// impact point than its own; by proximity alone that was the right foot's impact, and the right
// leg, which had carried the robot all along, went compliant.
// Talos pushed into a wall rests with its hands on it as supports: the rest stage's whole-body
// QPs ask those contacts to stop sliding within one period, which its torques cannot give, and
// most are infeasible (the previous command kept). `contacts relax on` (the scene's) solves them
// again with the no-sliding rows as a cost, then without the torque rows: none fails.
TEST(GainStrategies, ContactsRelaxAnswersTheQpsItsNoSlidingRowsMakeInfeasible) {
  const auto run = [](const std::string& relax) {
    LoadOptions o;
    o.strategy = "stiff";
    o.sets = {"controller.contacts_relax=" + relax};
    return Simulate(LoadScene(UKEMI_SOURCE_DIR "/scenes/matrix/talos_wall_push.fall", o));
  };
  const RunResult on = run("on"), off = run("off");
  ASSERT_TRUE(on.simulated && off.simulated) << on.messages << off.messages;
  const Metrics& m_on = on.report.metrics;
  const Metrics& m_off = off.report.metrics;
  EXPECT_GT(m_off.qp_failures, m_off.qp_solves / 10) << "the thesis's QPs fail here";
  EXPECT_EQ(m_off.qp_relaxed, 0);
  EXPECT_EQ(m_on.qp_failures, 0);
  EXPECT_GE(m_on.qp_relaxed, m_off.qp_failures / 2);
  EXPECT_LE(m_on.qp_relaxed, m_on.qp_solves);
}

TEST(GainStrategies, AFootStepsDownAsItsOwnLimb) {
  const DropRun run = Drop("adaptive", "side_fall", "1.1 s");
  ASSERT_TRUE(run.r.simulated) << run.r.messages;
  EXPECT_TRUE(HasEvent(run, "impact on left_foot"));
  EXPECT_TRUE(HasEvent(run, "adaptive gains on left_foot"));
  EXPECT_FALSE(HasEvent(run, "right_foot"));
}

}  // namespace
}  // namespace ukemi
