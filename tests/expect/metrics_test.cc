// ComputeMetrics on hand-built recordings whose metrics are known in closed form.
#include "expect/metrics.h"

#include <gtest/gtest.h>

#include "tests/common/recording_fixtures.h"

namespace ukemi {
namespace {

using testing::MakeRecording;

TEST(MetricsTest, ImuPeakIsLargestNormAndLargestAbsZSeparately) {
  Recording r = MakeRecording();
  r.imu_specific_force[500] = Eigen::Vector3d(3, 4, -12);  // norm 13
  r.imu_specific_force[300] = Eigen::Vector3d(0, 0, -12.5);
  const Metrics m = ComputeMetrics(r);
  ASSERT_TRUE(m.imu_peak_mps2);
  EXPECT_DOUBLE_EQ(*m.imu_peak_mps2, 13.0);
  EXPECT_DOUBLE_EQ(*m.imu_peak_z_mps2, 12.5);
}

TEST(MetricsTest, StandingStillReadsGravity) {
  const Metrics m = ComputeMetrics(MakeRecording());
  EXPECT_DOUBLE_EQ(*m.imu_peak_mps2, 9.81);
  EXPECT_EQ(m.joint_limit_hits, 0);
  EXPECT_FALSE(m.fall_detected_s);
  EXPECT_FALSE(m.first_impact_s);
  EXPECT_TRUE(m.first_impact_bodies.empty());
  EXPECT_FALSE(m.min_singularity_angle_deg);
  EXPECT_FALSE(m.qp_solve_ms_median);
  EXPECT_FALSE(m.qp_solve_ms_max);
}

TEST(MetricsTest, JointLimitHitsCountDistinctJointsInOrderOfFirstHit) {
  Recording r = MakeRecording();
  r.stop_hits = {{"L_KNEE_P", 0.40, 0.01, true},
                 {"R_KNEE_P", 0.45, 0.02, true},
                 {"L_KNEE_P", 0.60, 0.01, true}};
  const Metrics m = ComputeMetrics(r);
  EXPECT_EQ(m.joint_limit_hits, 2);
  EXPECT_EQ(m.joints_at_limit, (std::vector<std::string>{"L_KNEE_P", "R_KNEE_P"}));
}

TEST(MetricsTest, FallDetectedIsFirstFallingSample) {
  Recording r = MakeRecording();
  for (size_t s = 250; s < r.num_samples(); ++s) r.phase[s] = s < 400 ? "falling" : "impact";
  EXPECT_DOUBLE_EQ(*ComputeMetrics(r).fall_detected_s, 0.25);
}

TEST(MetricsTest, FirstImpactSkipsContactsAtStartAndGroupsOneRecordPeriod) {
  Recording r = MakeRecording();
  r.first_contacts = {{"R_ANKLE_R_LINK", "ground", 0.0, true},
                      {"BODY", "ground", 0.4515, false},
                      {"L_ANKLE_R_LINK", "ground", 0.4525, false},  // exactly one period later
                      {"HEAD", "ground", 0.4535, false}};           // two periods later
  MetricOptions options;
  options.record_period_s = 0.001;
  const Metrics m = ComputeMetrics(r, options);
  ASSERT_TRUE(m.first_impact_s);
  EXPECT_DOUBLE_EQ(*m.first_impact_s, 0.4515);
  EXPECT_EQ(m.first_impact_bodies, (std::vector<std::string>{"BODY", "L_ANKLE_R_LINK"}));
}

TEST(MetricsTest, FirstImpactPeakForceIsTheLargestOnTheFirstImpactBodies) {
  Recording r = MakeRecording();
  r.first_contacts = {{"FOOT", "ground", 0.0, true}, {"HAND", "ground", 0.45, false}};
  r.contact_bodies = {"FOOT", "HAND"};
  r.contact_normal_force.assign(r.num_samples() * 2, 0.0);
  r.contact_normal_force[100 * 2 + 0] = 900;  // The foot, a support from t = 0: not counted.
  r.contact_normal_force[460 * 2 + 1] = 350;
  r.contact_normal_force[470 * 2 + 1] = 420;
  const Metrics m = ComputeMetrics(r);
  ASSERT_TRUE(m.first_impact_peak_force_n);
  EXPECT_DOUBLE_EQ(*m.first_impact_peak_force_n, 420);
}

TEST(MetricsTest, FirstImpactPeriodInferredFromSamples) {
  Recording r = MakeRecording(101, 0.01);
  r.first_contacts = {
      {"A", "ground", 0.30, false}, {"B", "ground", 0.305, false}, {"C", "ground", 0.32, false}};
  EXPECT_EQ(ComputeMetrics(r).first_impact_bodies, (std::vector<std::string>{"A", "B"}));
}

TEST(MetricsTest, MaxTorqueRatioOverLimitedJointsOnly) {
  Recording r = MakeRecording();
  r.tau[600 * 2 + 0] = -120.0;  // joint 0: effort 100 → ratio 1.2
  r.tau[700 * 2 + 1] = 1e6;     // joint 1: unlimited, ignored
  EXPECT_DOUBLE_EQ(*ComputeMetrics(r).max_torque_ratio, 1.2);
  r.joint_effort = {0.0, 0.0};
  EXPECT_FALSE(ComputeMetrics(r).max_torque_ratio);
}

TEST(MetricsTest, MaxJointExcursionIsMeasuredFromTheFirstImpact) {
  Recording r = MakeRecording();                            // Every joint at 0.5 rad throughout.
  EXPECT_FALSE(ComputeMetrics(r).max_joint_excursion_rad);  // no impact
  r.q[100 * 2 + 0] = 2.0;                                   // before the impact: not counted
  r.first_contacts = {{"BODY", "ground", 0.3, false}};
  r.q[500 * 2 + 1] = 0.1;  // L_KNEE_P gives 0.4 rad after it
  r.q[600 * 2 + 0] = 0.7;  // R_KNEE_P 0.2 rad
  const Metrics m = ComputeMetrics(r);
  EXPECT_NEAR(*m.max_joint_excursion_rad, 0.4, 1e-12);
  EXPECT_EQ(m.max_excursion_joint, "L_KNEE_P");
}

TEST(MetricsTest, GainChatterIsTotalVariationOverRangeAfterTheFirstImpact) {
  Recording r = MakeRecording();              // Both joints' K at 1000 N·m/rad throughout.
  EXPECT_FALSE(ComputeMetrics(r).k_chatter);  // no impact
  r.first_contacts = {{"BODY", "ground", 0.3, false}};
  const size_t n = r.num_samples();
  // Joint 0: K jumps to 0 before the impact (not counted), then rises once to 3000 and stays:
  // a monotone rise from 1000, chatter 1. Joint 1: between 0 and 1000 every 10 samples after
  // 0.5 s: each change is its whole range, so the chatter is the number of changes.
  for (size_t s = 0; s < n; ++s) {
    if (r.t[s] < 0.2) r.K[s * 2 + 0] = 0;
    if (r.t[s] > 0.6) r.K[s * 2 + 0] = 3000;
  }
  EXPECT_NEAR(*ComputeMetrics(r).k_chatter, 1.0, 1e-12);
  EXPECT_EQ(ComputeMetrics(r).k_chatter_joint, "R_KNEE_P");
  int changes = 0;
  for (size_t s = 0; s < n; ++s)
    if (r.t[s] >= 0.5 && (s / 10) % 2 == 1) r.K[s * 2 + 1] = 0;
  for (size_t s = 1; s < n; ++s)
    if (r.t[s] >= 0.3 && r.K[s * 2 + 1] != r.K[(s - 1) * 2 + 1]) ++changes;
  const Metrics m = ComputeMetrics(r);
  ASSERT_TRUE(m.k_chatter);
  EXPECT_NEAR(*m.k_chatter, changes, 1e-9);
  EXPECT_GT(changes, 20);
  EXPECT_EQ(m.k_chatter_joint, "L_KNEE_P");
}

/// Gives `r` one contact per sample of each body `touching(s)` lists (contact_bodies indices).
template <typename F>
void SetContacts(Recording& r, F touching) {
  r.contacts.clear();
  r.contacts_begin.assign(1, 0);
  for (size_t s = 0; s < r.num_samples(); ++s) {
    for (int k : touching(s)) {
      ContactSample c;
      c.contact_body = k;
      r.contacts.push_back(c);
    }
    r.contacts_begin.push_back(r.contacts.size());
  }
}

TEST(MetricsTest, LastImpactIsTheLatestContactStartAfterFiftyQuietMilliseconds) {
  // Samples every 1 ms; bodies 0 and 1 are the soles (touching from t = 0), 2 a hand.
  Recording r = MakeRecording();
  r.contact_bodies.push_back("R_hand");
  auto run = [&](auto hand) {
    SetContacts(r, [&](size_t s) {
      std::vector<int> k = {0, 1};
      if (hand(s)) k.push_back(2);
      return k;
    });
    return ComputeMetrics(r);
  };
  auto between = [](size_t a, size_t b) { return [=](size_t s) { return s >= a && s < b; }; };
  // No impact: no last impact, whatever the samples show.
  EXPECT_FALSE(run(between(400, 1001)).last_impact_s);
  r.first_contacts = {{"R_ANKLE_R_LINK", "ground", 0.0, true}, {"R_hand", "ground", 0.3995, false}};
  // One impact, seen at the next sample (0.4 s, within one record period): the first impact.
  EXPECT_DOUBLE_EQ(*run(between(400, 1001)).last_impact_s, 0.3995);
  // The hand leaves at 0.5 s and lands again at 0.6 s, after 100 ms without a touch.
  auto twice = [](size_t s) { return (s >= 400 && s < 500) || s >= 600; };
  EXPECT_DOUBLE_EQ(*run(twice).last_impact_s, 0.6);
  // Last touch at 0.549 s, again at 0.599 s: it touched within the 50 ms before, no impact.
  EXPECT_DOUBLE_EQ(*run([](size_t s) { return (s >= 400 && s < 550) || s >= 599; }).last_impact_s,
                   0.3995);
  // Again at 0.6 s: no touch in [0.55 s, 0.6 s), an impact.
  EXPECT_DOUBLE_EQ(*run([](size_t s) { return (s >= 400 && s < 550) || s >= 600; }).last_impact_s,
                   0.6);
  // Chatter in and out every 10 ms after 0.7 s is one contact; its first start counts.
  EXPECT_DOUBLE_EQ(*run([](size_t s) {
                      return (s >= 400 && s < 500) || (s >= 700 && (s / 10) % 2 == 0);
                    }).last_impact_s,
                   0.7);
  // The soles, touching since t = 0, lift at 0.8 s and land at 0.9 s: an impact too.
  SetContacts(r, [](size_t s) {
    std::vector<int> k;
    if (s < 800 || s >= 900) k = {0, 1};
    if (s >= 400) k.push_back(2);
    return k;
  });
  EXPECT_DOUBLE_EQ(*ComputeMetrics(r).last_impact_s, 0.9);
}

TEST(MetricsTest, ComRiseIsTheHighestCoMAfterTheLastImpactAboveItsHeightThere) {
  Recording r = MakeRecording();  // CoM at 0.7 m throughout.
  r.contact_bodies.push_back("R_hand");
  SetContacts(r, [](size_t s) { return s >= 600 ? std::vector<int>{2} : std::vector<int>{}; });
  EXPECT_FALSE(ComputeMetrics(r).com_rise_after_last_impact_m);  // no impact
  r.first_contacts = {{"BODY", "ground", 0.3, false}};
  for (size_t s = 0; s < r.num_samples(); ++s) r.com[s].z() = 0.7 - 0.0005 * static_cast<double>(s);
  r.com[500].z() = 1.0;  // before the last impact (0.6 s): not counted
  Metrics m = ComputeMetrics(r);
  ASSERT_TRUE(m.last_impact_s);
  EXPECT_DOUBLE_EQ(*m.last_impact_s, 0.6);
  EXPECT_DOUBLE_EQ(*m.com_rise_after_last_impact_m, 0.0);  // only falls after it
  r.com[800].z() = r.com[600].z() + 0.04;  // a bounce 4 cm above the height at 0.6 s
  EXPECT_NEAR(*ComputeMetrics(r).com_rise_after_last_impact_m, 0.04, 1e-12);
}

TEST(MetricsTest, RestTimeWhenComSpeedDropsBelowOneCentimetrePerSecond) {
  // v(t) = 1 − t m/s until it reaches 0: below 0.01 m/s for t > 0.99 s, first sample 0.991 s.
  Recording r = MakeRecording();
  for (size_t s = 0; s < r.num_samples(); ++s)
    r.com_velocity[s] = Eigen::Vector3d(std::max(0.0, 1.0 - r.t[s]), 0, 0);
  r.first_contacts = {{"BODY", "ground", 0.3, false}};
  const Metrics m = ComputeMetrics(r);
  ASSERT_TRUE(m.rest_time_s);
  EXPECT_NEAR(*m.rest_time_s, 0.991, 1e-12);
  EXPECT_NEAR(*m.final_com_speed_mps, 0.0, 1e-12);
}

TEST(MetricsTest, RestTimeRestartsWhenTheRobotMovesAgain) {
  Recording r = MakeRecording();
  r.com_velocity[800] = Eigen::Vector3d(0, 0, -0.02);
  EXPECT_NEAR(*ComputeMetrics(r).rest_time_s, 0.801, 1e-12);
}

TEST(MetricsTest, RestTimeIsNotBeforeFirstImpact) {
  Recording r = MakeRecording();
  r.first_contacts = {{"BODY", "ground", 0.5, false}};
  EXPECT_NEAR(*ComputeMetrics(r).rest_time_s, 0.5, 1e-12);
}

TEST(MetricsTest, NeverAtRestIsNull) {
  Recording r = MakeRecording();
  r.com_velocity.back() = Eigen::Vector3d(0, 0.05, 0);
  const Metrics m = ComputeMetrics(r);
  EXPECT_FALSE(m.rest_time_s);
  EXPECT_DOUBLE_EQ(*m.final_com_speed_mps, 0.05);
}

TEST(MetricsTest, ALandingIsTheHandsFirstContactAfterTheDetection) {
  Recording r = MakeRecording(1001, 0.001);
  r.contact_bodies.push_back("R_hand");
  for (size_t s = 200; s < r.phase.size(); ++s) r.phase[s] = "falling";
  // The hand brushes the ground before the detection (ignored), then lands at 0.3 s.
  r.contacts_begin.assign(1, 0);
  for (size_t s = 0; s < r.t.size(); ++s) {
    if (s == 100 || s >= 300) {
      ContactSample c;
      c.contact_body = 2;
      c.point_W = s == 100 ? Eigen::Vector3d(0.2, 0, 0) : Eigen::Vector3d(1.0, 0, 0);
      c.normal_force = 50;
      r.contacts.push_back(c);
    }
    r.contacts_begin.push_back(r.contacts.size());
  }
  r.first_contacts = {{"R_hand", "ground", 0.1, false}};
  ControllerLog::Landing l;
  l.limb = "right_hand";
  l.body = "R_hand";
  l.surface = "ground";
  l.bip = Eigen::Vector3d(1.03, 0.04, 0);
  l.chosen_at_s = 0.295;
  r.controller.landings = {l};
  const Metrics m = ComputeMetrics(r);
  ASSERT_EQ(m.landings.size(), 1u);
  const Metrics::Landing& out = m.landings[0];
  ASSERT_TRUE(out.landed && out.landed_s && out.distance_m);
  EXPECT_DOUBLE_EQ(*out.landed_s, 0.3);
  EXPECT_EQ(*out.landed, Eigen::Vector3d(1.0, 0, 0));
  EXPECT_NEAR(*out.distance_m, 0.05, 1e-12);
  EXPECT_EQ(out.chosen_s, 0.295);
  EXPECT_EQ(out.landed_surface, "ground");
}

TEST(MetricsTest, RealtimeFactorAndControlTicks) {
  const Metrics m = ComputeMetrics(MakeRecording());  // 1 s simulated in 0.1 s
  EXPECT_NEAR(*m.realtime_factor, 10.0, 1e-12);
  EXPECT_EQ(m.control_ticks, 200);
}

TEST(MetricsTest, EmptyRecordingHasNoValues) {
  const Metrics m = ComputeMetrics(Recording{});
  EXPECT_FALSE(m.imu_peak_mps2);
  EXPECT_FALSE(m.max_torque_ratio);
  EXPECT_FALSE(m.final_com_speed_mps);
  EXPECT_FALSE(m.rest_time_s);
  EXPECT_FALSE(m.realtime_factor);
  EXPECT_EQ(SimulatedTime(Recording{}), 0.0);
}

}  // namespace
}  // namespace ukemi
