#include "expect/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ukemi {
namespace {

double RecordPeriod(const Recording& rec, const MetricOptions& options) {
  if (options.record_period_s > 0) return options.record_period_s;
  if (rec.t.size() >= 2) return rec.t[1] - rec.t[0];
  return 0;
}

void ComputeImu(const Recording& rec, Metrics& m) {
  if (rec.imu_specific_force.empty()) return;
  double peak = 0, peak_z = 0;
  for (const Eigen::Vector3d& f : rec.imu_specific_force) {
    peak = std::max(peak, f.norm());
    peak_z = std::max(peak_z, std::abs(f.z()));
  }
  m.imu_peak_mps2 = peak;
  m.imu_peak_z_mps2 = peak_z;
}

void ComputeStops(const Recording& rec, Metrics& m) {
  for (const StopHit& hit : rec.stop_hits) {
    if (std::find(m.joints_at_limit.begin(), m.joints_at_limit.end(), hit.joint) ==
        m.joints_at_limit.end())
      m.joints_at_limit.push_back(hit.joint);
  }
  m.joint_limit_hits = static_cast<int>(m.joints_at_limit.size());
}

void ComputeFirstImpact(const Recording& rec, double period, Metrics& m) {
  for (const FirstContact& c : rec.first_contacts) {
    if (c.at_start) continue;
    if (!m.first_impact_s || c.time_s < *m.first_impact_s) m.first_impact_s = c.time_s;
  }
  if (!m.first_impact_s) return;
  // One record period, plus slack for rounding in sample times.
  const double window = period + 1e-9;
  for (const FirstContact& c : rec.first_contacts) {
    if (c.at_start || c.time_s - *m.first_impact_s > window) continue;
    if (std::find(m.first_impact_bodies.begin(), m.first_impact_bodies.end(), c.body) ==
        m.first_impact_bodies.end())
      m.first_impact_bodies.push_back(c.body);
  }
  const size_t nb = rec.contact_bodies.size();
  if (nb == 0) return;
  const size_t n = std::min(rec.num_samples(), rec.contact_normal_force.size() / nb);
  for (const std::string& body : m.first_impact_bodies) {
    const auto it = std::find(rec.contact_bodies.begin(), rec.contact_bodies.end(), body);
    if (it == rec.contact_bodies.end()) continue;
    const auto k = static_cast<size_t>(it - rec.contact_bodies.begin());
    double peak = 0;
    for (size_t s = 0; s < n; ++s) peak = std::max(peak, rec.contact_normal_force[s * nb + k]);
    m.first_impact_peak_force_n = std::max(m.first_impact_peak_force_n.value_or(0.0), peak);
  }
}

void ComputeLastImpact(const Recording& rec, double period, const MetricOptions& options,
                       Metrics& m) {
  if (!m.first_impact_s) return;
  m.last_impact_s = m.first_impact_s;
  const size_t nb = rec.contact_bodies.size();
  const size_t n = std::min(rec.num_samples(),
                            rec.contacts_begin.empty() ? size_t{0} : rec.contacts_begin.size() - 1);
  // Per body: touching at the previous sample, and the last sample time it touched.
  std::vector<char> before(nb, 0), now(nb, 0);
  std::vector<std::optional<double>> last_touch(nb);
  const double after = *m.first_impact_s + period + 1e-9;  // Part of the first impact until then.
  for (size_t s = 0; s < n; ++s) {
    std::fill(now.begin(), now.end(), 0);
    for (size_t c = rec.contacts_begin[s]; c < rec.contacts_begin[s + 1] && c < rec.contacts.size();
         ++c) {
      const int k = rec.contacts[c].contact_body;
      if (k >= 0 && static_cast<size_t>(k) < nb) now[static_cast<size_t>(k)] = 1;
    }
    for (size_t k = 0; k < nb; ++k) {
      if (!now[k]) continue;
      // Quiet: no touch within impact_quiet_s before (1e-9 s of slack for sample-time rounding).
      const bool quiet =
          !last_touch[k] || rec.t[s] - *last_touch[k] > options.impact_quiet_s + 1e-9;
      if (s > 0 && !before[k] && quiet && rec.t[s] > after) m.last_impact_s = rec.t[s];
      last_touch[k] = rec.t[s];
    }
    before.swap(now);
  }
}

void ComputeComRise(const Recording& rec, Metrics& m) {
  if (!m.last_impact_s) return;
  const size_t n = std::min(rec.num_samples(), rec.com.size());
  size_t s0 = 0;
  while (s0 < n && rec.t[s0] < *m.last_impact_s) ++s0;
  if (s0 >= n) return;
  double top = rec.com[s0].z();
  for (size_t s = s0; s < n; ++s) top = std::max(top, rec.com[s].z());
  m.com_rise_after_last_impact_m = top - rec.com[s0].z();
}

void ComputeTorqueRatio(const Recording& rec, Metrics& m) {
  const size_t nj = rec.nj();
  const size_t n = std::min(rec.num_samples(), nj == 0 ? 0 : rec.tau.size() / nj);
  for (size_t j = 0; j < nj && j < rec.joint_effort.size(); ++j) {
    const double effort = rec.joint_effort[j];
    if (!(effort > 0) || n == 0) continue;
    double peak = 0;
    for (size_t s = 0; s < n; ++s) peak = std::max(peak, std::abs(rec.Joint(rec.tau, s, j)));
    m.max_torque_ratio = std::max(m.max_torque_ratio.value_or(0.0), peak / effort);
  }
}

/// The samples of a per-joint `series` from the first impact on: [first, end); first == end
/// without an impact or samples.
struct AfterImpact {
  size_t first = 0, end = 0;
};
AfterImpact SamplesAfterImpact(const Recording& rec, const std::vector<double>& series,
                               const Metrics& m) {
  const size_t nj = rec.nj();
  AfterImpact a;
  a.end = std::min(rec.num_samples(), nj == 0 ? 0 : series.size() / nj);
  if (!m.first_impact_s) return {a.end, a.end};
  while (a.first < a.end && rec.t[a.first] < *m.first_impact_s) ++a.first;
  return a;
}

void ComputeExcursion(const Recording& rec, Metrics& m) {
  const size_t nj = rec.nj();
  const auto [s0, n] = SamplesAfterImpact(rec, rec.q, m);
  if (s0 >= n) return;
  double best = 0;
  size_t joint = 0;
  for (size_t j = 0; j < nj; ++j)
    for (size_t s = s0; s < n; ++s)
      if (const double d = std::abs(rec.Joint(rec.q, s, j) - rec.Joint(rec.q, s0, j)); d > best) {
        best = d;
        joint = j;
      }
  m.max_joint_excursion_rad = best;
  if (joint < rec.joint_names.size()) m.max_excursion_joint = rec.joint_names[joint];
}

void ComputeGainChatter(const Recording& rec, Metrics& m) {
  const size_t nj = rec.nj();
  const auto [s0, n] = SamplesAfterImpact(rec, rec.K, m);
  if (s0 >= n) return;
  for (size_t j = 0; j < nj; ++j) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, variation = 0;
    for (size_t s = s0; s < n; ++s) {
      const double k = rec.Joint(rec.K, s, j);
      lo = std::min(lo, k);
      hi = std::max(hi, k);
      if (s > s0) variation += std::abs(k - rec.Joint(rec.K, s - 1, j));
    }
    // A range below 1e-9 of the gain (or of 1 N·m/rad) is rounding, not a change.
    if (!(hi - lo > 1e-9 * std::max(1.0, std::abs(hi)))) continue;
    const double chatter = variation / (hi - lo);
    if (!m.k_chatter || chatter > *m.k_chatter) {
      m.k_chatter = chatter;
      m.k_chatter_joint = j < rec.joint_names.size() ? rec.joint_names[j] : "";
    }
  }
}

void ComputeRest(const Recording& rec, const MetricOptions& options, Metrics& m) {
  const size_t n = std::min(rec.num_samples(), rec.com_velocity.size());
  if (n == 0) return;
  m.final_com_speed_mps = rec.com_velocity[n - 1].norm();
  // The rest interval starts after the last sample that moved at or above the threshold.
  size_t start = 0;
  for (size_t s = n; s-- > 0;) {
    if (!(rec.com_velocity[s].norm() < options.rest_speed_mps)) {
      start = s + 1;
      break;
    }
  }
  const double after = m.first_impact_s.value_or(rec.t.front());
  while (start < n && rec.t[start] < after) ++start;
  if (start < n) m.rest_time_s = rec.t[start];
}

void ComputeFallDetected(const Recording& rec, const MetricOptions& options, Metrics& m) {
  const size_t n = std::min(rec.num_samples(), rec.phase.size());
  for (size_t s = 0; s < n; ++s) {
    if (rec.phase[s] == options.falling_phase) {
      m.fall_detected_s = rec.t[s];
      return;
    }
  }
}

void ComputeController(const Recording& rec, Metrics& m) {
  const ControllerLog& log = rec.controller;
  m.min_singularity_angle_deg = log.min_singularity_angle_deg;
  m.qp_solves = log.qp_solves;
  m.qp_failures = log.qp_failures;
  m.qp_relaxed = log.qp_relaxed;
  m.qp_backend = log.qp_backend;
  m.fall_type = log.fall_type;
  auto median_max = [](std::vector<double> t, std::optional<double>& median,
                       std::optional<double>& max) {
    if (t.empty()) return;
    std::nth_element(t.begin(), t.begin() + static_cast<long>(t.size() / 2), t.end());
    median = t[t.size() / 2];
    max = *std::max_element(t.begin(), t.end());
  };
  median_max(log.qp_solve_ms, m.qp_solve_ms_median, m.qp_solve_ms_max);
  median_max(log.tick_ms, m.control_tick_ms_median, m.control_tick_ms_max);
  if (!log.qp_backend.empty()) m.controller_time_s = log.total_tick_ms / 1000;
  const double after = m.fall_detected_s.value_or(0.0);
  for (const ControllerLog::Landing& l : log.landings) {
    Metrics::Landing out;
    out.limb = l.limb;
    out.body = l.body;
    out.surface = l.surface;
    out.bip = l.bip;
    out.chosen_s = l.chosen_at_s;
    int body = -1;
    for (size_t k = 0; k < rec.contact_bodies.size(); ++k)
      if (rec.contact_bodies[k] == l.body) body = static_cast<int>(k);
    for (size_t s = 0; body >= 0 && s + 1 < rec.contacts_begin.size() && !out.landed; ++s) {
      if (rec.t[s] < after) continue;
      for (size_t c = rec.contacts_begin[s]; c < rec.contacts_begin[s + 1]; ++c) {
        if (rec.contacts[c].contact_body != body) continue;
        out.landed = rec.contacts[c].point_W;
        out.landed_s = rec.t[s];
        out.distance_m = (*out.landed - l.bip).norm();
        break;
      }
    }
    for (const FirstContact& f : rec.first_contacts)
      if (f.body == l.body && out.landed_s && f.time_s <= *out.landed_s + 1e-9)
        out.landed_surface = f.surface;
    m.landings.push_back(out);
  }
}

}  // namespace

double SimulatedTime(const Recording& recording) {
  return recording.t.empty() ? 0.0 : recording.t.back();
}

Metrics ComputeMetrics(const Recording& recording, const MetricOptions& options) {
  Metrics m;
  ComputeImu(recording, m);
  ComputeStops(recording, m);
  ComputeFallDetected(recording, options, m);
  ComputeFirstImpact(recording, RecordPeriod(recording, options), m);
  ComputeLastImpact(recording, RecordPeriod(recording, options), options, m);
  ComputeComRise(recording, m);
  ComputeTorqueRatio(recording, m);
  ComputeExcursion(recording, m);
  ComputeGainChatter(recording, m);
  ComputeRest(recording, options, m);
  m.control_ticks = recording.control_ticks;
  ComputeController(recording, m);
  const double sim_time = SimulatedTime(recording);
  if (recording.wall_time_s > 0 && sim_time > 0)
    m.realtime_factor = sim_time / recording.wall_time_s;
  return m;
}

}  // namespace ukemi
