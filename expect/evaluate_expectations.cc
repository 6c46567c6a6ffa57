#include "expect/evaluate_expectations.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ukemi {
namespace {

constexpr double kDegPerRad = 57.29577951308232;
/// Fall-singularity margin (thesis Def. 1; DESIGN.md §6: angles ≥ 10°) when none is written.
constexpr double kDefaultSingularityMarginDeg = 10.0;

std::string BodyName(const std::string& name, const RobotDescription* robot) {
  if (robot == nullptr) return name;
  const int b = robot->FindBody(name);
  if (b < 0 || b >= static_cast<int>(robot->bodies.size())) return name;
  return robot->bodies[static_cast<size_t>(b)].name;
}

std::string Seconds(double t) { return fmt::format("{:.4g} s", t); }

void NoJointLimitHit(const Metrics& m, ExpectationResult& r) {
  r.measured = m.joint_limit_hits;
  r.limit = 0;
  r.passed = m.joint_limit_hits == 0;
  r.detail = r.passed ? "no joint reached a mechanical stop"
                      : fmt::format("{} joint(s) reached a stop: {}", m.joint_limit_hits,
                                    fmt::join(m.joints_at_limit, ", "));
}

void ImuPeakBelow(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit = e.limit;
  r.measured = m.imu_peak_mps2;
  if (!m.imu_peak_mps2) {
    r.detail = "the run recorded no IMU sample";
    return;
  }
  r.passed = *m.imu_peak_mps2 < e.limit;
  r.detail = fmt::format("IMU peak {:.4g} m/s^2 ({:.3g} g)", *m.imu_peak_mps2,
                         *m.imu_peak_mps2 / 9.80665);
}

void TorquesWithinLimits(const Metrics& m, ExpectationResult& r) {
  r.limit = 1.0;
  r.measured = m.max_torque_ratio;
  if (!m.max_torque_ratio) {
    r.passed = true;
    r.detail = "no joint has a torque limit";
    return;
  }
  r.passed = *m.max_torque_ratio <= 1.0 + kTorqueRatioTolerance;
  r.detail = fmt::format("largest |tau|/tau_max {:.4g}", *m.max_torque_ratio);
}

void FallDetectedWithin(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit = e.limit;
  r.measured = m.fall_detected_s;
  r.passed = m.fall_detected_s && *m.fall_detected_s <= e.limit;
  r.detail = m.fall_detected_s ? "fall detected at " + Seconds(*m.fall_detected_s)
                               : "no fall was detected";
}

void NoFallDetected(const Metrics& m, ExpectationResult& r) {
  r.measured = m.fall_detected_s;
  r.passed = !m.fall_detected_s;
  r.detail = m.fall_detected_s ? "fall detected at " + Seconds(*m.fall_detected_s)
                               : "no fall was detected";
}

void FirstContactOn(const ExpectationSpec& e, const Metrics& m, const RobotDescription* robot,
                    ExpectationResult& r) {
  r.measured = m.first_impact_s;
  if (m.first_impact_bodies.empty()) {
    r.detail = "no body touched a surface after t = 0";
    return;
  }
  std::vector<std::string> allowed;
  for (const std::string& b : e.bodies) {
    allowed.push_back(b);
    allowed.push_back(BodyName(b, robot));
  }
  std::vector<std::string> others;
  for (const std::string& b : m.first_impact_bodies)
    if (std::find(allowed.begin(), allowed.end(), b) == allowed.end()) others.push_back(b);
  r.passed = others.empty();
  r.detail = fmt::format("first contact at {} on {{{}}}", Seconds(*m.first_impact_s),
                         fmt::join(m.first_impact_bodies, ", "));
  if (!r.passed) r.detail += fmt::format("; not expected: {}", fmt::join(others, ", "));
}

void AtRestBy(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit = e.limit;
  r.measured = m.rest_time_s;
  r.passed = m.rest_time_s && *m.rest_time_s <= e.limit;
  r.detail = m.rest_time_s
                 ? "CoM speed below 1 cm/s from " + Seconds(*m.rest_time_s) + " on"
                 : fmt::format("never at rest (final CoM speed {:.3g} m/s)",
                               m.final_com_speed_mps.value_or(0.0));
}

void AtRestAfterImpact(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit = e.limit;
  if (!m.first_impact_s) {
    r.detail = "no impact in this run";
    return;
  }
  if (!m.rest_time_s) {
    r.detail = fmt::format("never at rest after the impact at {} (final CoM speed {:.3g} m/s)",
                           Seconds(*m.first_impact_s), m.final_com_speed_mps.value_or(0.0));
    return;
  }
  r.measured = *m.rest_time_s - *m.first_impact_s;
  r.passed = *r.measured <= e.limit;
  r.detail = "CoM speed below 1 cm/s " + Seconds(*r.measured) + " after the first impact (at " +
             Seconds(*m.first_impact_s) + ")";
}

void AtRestAfterLastImpact(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit = e.limit;
  if (!m.last_impact_s) {
    r.detail = "no impact in this run";
    return;
  }
  if (!m.rest_time_s) {
    r.detail = fmt::format("never at rest after the last impact at {} (final CoM speed {:.3g} m/s)",
                           Seconds(*m.last_impact_s), m.final_com_speed_mps.value_or(0.0));
    return;
  }
  // At rest from before the last impact on: at rest at it.
  r.measured = std::max(0.0, *m.rest_time_s - *m.last_impact_s);
  r.passed = *r.measured <= e.limit;
  r.detail = "CoM speed below 1 cm/s " + Seconds(*r.measured) + " after the last impact (at " +
             Seconds(*m.last_impact_s) + ")";
}

void KChatterBelow(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit = e.limit;
  r.measured = m.k_chatter.value_or(0.0);
  r.passed = *r.measured < e.limit;
  if (m.k_chatter)
    r.detail = fmt::format("K chatter {:.4g} on {}", *m.k_chatter, m.k_chatter_joint);
  else if (!m.first_impact_s)
    r.detail = "no impact, so no gain after it: K chatter 0";
  else
    r.detail = "no joint's K changed after the first impact: K chatter 0";
}

void QpFailuresBelow(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit = e.limit;
  if (m.qp_solves == 0 && m.qp_failures > 0) {
    // A QP that could not be built counts as a failure without a solve.
    r.detail = fmt::format("{} QP failure(s) and no solve", m.qp_failures);
    return;
  }
  r.measured = m.qp_solves == 0
                   ? 0.0
                   : static_cast<double>(m.qp_failures) / static_cast<double>(m.qp_solves);
  r.passed = *r.measured < e.limit;
  r.detail = m.qp_solves == 0 ? "no QP was solved in this run: 0 % failed"
                              : fmt::format("{} of {} QP solves failed ({:.3g} %)", m.qp_failures,
                                            m.qp_solves, 100 * *r.measured);
}

void ComRiseBelow(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit = e.limit;
  r.measured = m.com_rise_after_last_impact_m;
  if (!m.last_impact_s) {
    r.detail = "no impact in this run, so no last impact to measure the CoM from";
    return;
  }
  if (!m.com_rise_after_last_impact_m) {
    r.detail = "no sample at or after the last impact at " + Seconds(*m.last_impact_s);
    return;
  }
  r.passed = *m.com_rise_after_last_impact_m < e.limit;
  r.detail = fmt::format("CoM rose {:.4g} m at most after the last impact (at {})",
                         *m.com_rise_after_last_impact_m, Seconds(*m.last_impact_s));
}

void NoFallSingularity(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  double margin = kDefaultSingularityMarginDeg;
  if (e.limit > 0) margin = e.unit == "rad" ? e.limit * kDegPerRad : e.limit;
  r.unit = "deg";
  r.limit = margin;
  r.measured = m.min_singularity_angle_deg;
  if (!m.min_singularity_angle_deg) {
    r.detail = "the singularity angle was not computed for this run";
    return;
  }
  r.passed = *m.min_singularity_angle_deg >= margin;
  r.detail = fmt::format("smallest angle to a fall singularity {:.3g} deg",
                         *m.min_singularity_angle_deg);
}

void MaxContactForceBelow(const ExpectationSpec& e, const Recording& rec,
                          const RobotDescription* robot, ExpectationResult& r) {
  r.limit = e.limit;
  const std::string written = e.bodies.empty() ? std::string() : e.bodies.front();
  const std::string body = BodyName(written, robot);
  auto it = std::find(rec.contact_bodies.begin(), rec.contact_bodies.end(), written);
  if (it == rec.contact_bodies.end())
    it = std::find(rec.contact_bodies.begin(), rec.contact_bodies.end(), body);
  if (it == rec.contact_bodies.end()) {
    r.detail = "body '" + written + "' carries no collision geometry";
    return;
  }
  const size_t k = static_cast<size_t>(it - rec.contact_bodies.begin());
  const size_t nc = rec.contact_bodies.size();
  double peak = 0;
  double at = 0;
  for (size_t s = 0; s < rec.num_samples() && s * nc + k < rec.contact_normal_force.size(); ++s) {
    const double f = std::abs(rec.contact_normal_force[s * nc + k]);
    if (f > peak) {
      peak = f;
      at = rec.t[s];
    }
  }
  r.measured = peak;
  r.passed = peak < e.limit;
  r.detail = fmt::format("peak normal force on {} {:.4g} N at {}", *it, peak, Seconds(at));
}

void ComHeightAboveAtEnd(const ExpectationSpec& e, const Recording& rec, ExpectationResult& r) {
  r.limit = e.limit;
  if (rec.com.empty()) {
    r.detail = "the run recorded no sample";
    return;
  }
  r.measured = rec.com.back().z();
  r.passed = rec.com.back().z() > e.limit;
  r.detail = fmt::format("final CoM height {:.4g} m", rec.com.back().z());
}

void FirstImpactWithin(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  r.limit_low = e.limit;
  r.limit = e.limit2;
  r.measured = m.first_impact_s;
  r.passed = m.first_impact_s && *m.first_impact_s >= e.limit && *m.first_impact_s <= e.limit2;
  r.detail = m.first_impact_s ? "first impact at " + Seconds(*m.first_impact_s)
                              : "no body touched a surface after t = 0";
}

void HandsLandNearBip(const ExpectationSpec& e, const Metrics& m, ExpectationResult& r) {
  // Every hand the landing search aimed (§3.2.1) lands first on the surface it chose, its
  // contact within the limit of its BIP; the measure is the largest distance.
  r.limit = e.limit;
  if (m.landings.empty()) {
    r.detail = "the landing search aimed no hand";
    return;
  }
  double worst = 0;
  std::vector<std::string> parts;
  bool ok = true;
  for (const Metrics::Landing& l : m.landings) {
    if (!l.distance_m) {
      parts.push_back(fmt::format("{} never touched anything", l.body));
      ok = false;
      continue;
    }
    // The choice names a face ("desk/top"), the contact the surface ("desk").
    const std::string chosen = l.surface.substr(0, l.surface.find('/'));
    const bool on_it = l.landed_surface.empty() || l.landed_surface == chosen;
    worst = std::max(worst, *l.distance_m);
    ok = ok && on_it && *l.distance_m <= e.limit;
    parts.push_back(fmt::format("{} {:.3g} m from its BIP on {}{}", l.body, *l.distance_m,
                                l.surface, on_it ? "" : ", but landed on " + l.landed_surface));
  }
  r.measured = worst;
  r.passed = ok;
  r.detail = fmt::format("{}", fmt::join(parts, "; "));
}

/// The sample time at which `value(s)` is largest (ties: the first); nullopt without samples.
template <typename F>
std::optional<double> TimeOfLargest(const Recording& rec, size_t n, F value) {
  std::optional<double> at;
  double best = 0;
  for (size_t s = 0; s < n && s < rec.t.size(); ++s) {
    const double v = value(s);
    if (!at || v > best) {
      best = v;
      at = rec.t[s];
    }
  }
  return at;
}

/// ExpectationResult::time_s of an expectation of kind `kind`.
std::optional<double> VerdictTime(const ExpectationSpec& e, const Recording& rec, const Metrics& m,
                                  const RobotDescription* robot) {
  switch (e.kind) {
    case ExpectationKind::kNoJointLimitHit: {
      std::optional<double> first;
      for (const StopHit& hit : rec.stop_hits)
        if (!first || hit.time_s < *first) first = hit.time_s;
      return first;
    }
    case ExpectationKind::kImuPeakBelow:
      return TimeOfLargest(rec, rec.imu_specific_force.size(),
                           [&](size_t s) { return rec.imu_specific_force[s].norm(); });
    case ExpectationKind::kTorquesWithinLimits: {
      const size_t nj = rec.nj();
      const size_t n = nj == 0 ? 0 : rec.tau.size() / nj;
      if (!m.max_torque_ratio) return std::nullopt;
      return TimeOfLargest(rec, n, [&](size_t s) {
        double worst = 0;
        for (size_t j = 0; j < nj && j < rec.joint_effort.size(); ++j)
          if (rec.joint_effort[j] > 0)
            worst = std::max(worst, std::abs(rec.Joint(rec.tau, s, j)) / rec.joint_effort[j]);
        return worst;
      });
    }
    case ExpectationKind::kFallDetectedWithin:
    case ExpectationKind::kNoFallDetected:
      return m.fall_detected_s;
    case ExpectationKind::kFirstContactOn:
    case ExpectationKind::kFirstImpactWithin:
    case ExpectationKind::kNoFallSingularity:
      return m.first_impact_s;
    case ExpectationKind::kAtRestBy:
    case ExpectationKind::kAtRestAfterImpact:
      if (m.rest_time_s) return m.rest_time_s;
      return rec.t.empty() ? std::nullopt : std::optional<double>(rec.t.back());
    case ExpectationKind::kAtRestAfterLastImpact:
      if (!m.last_impact_s) return std::nullopt;
      if (m.rest_time_s) return std::max(*m.rest_time_s, *m.last_impact_s);
      return rec.t.empty() ? std::nullopt : std::optional<double>(rec.t.back());
    case ExpectationKind::kKChatterBelow: {
      // The largest step of the chattering joint's K after the first impact.
      const auto j = std::find(rec.joint_names.begin(), rec.joint_names.end(), m.k_chatter_joint);
      const size_t nj = rec.nj();
      if (!m.k_chatter || !m.first_impact_s || j == rec.joint_names.end()) return std::nullopt;
      const auto k = static_cast<size_t>(j - rec.joint_names.begin());
      const size_t n = std::min(rec.num_samples(), rec.K.size() / nj);
      return TimeOfLargest(rec, n, [&](size_t s) {
        if (s == 0 || rec.t[s - 1] < *m.first_impact_s) return 0.0;
        return std::abs(rec.Joint(rec.K, s, k) - rec.Joint(rec.K, s - 1, k));
      });
    }
    case ExpectationKind::kQpFailuresBelow:
      return std::nullopt;  // A share of the whole run.
    case ExpectationKind::kComRiseBelow: {
      // The CoM's highest sample from the last impact on.
      if (!m.com_rise_after_last_impact_m) return std::nullopt;
      return TimeOfLargest(rec, std::min(rec.num_samples(), rec.com.size()), [&](size_t s) {
        return rec.t[s] < *m.last_impact_s ? -std::numeric_limits<double>::infinity()
                                           : rec.com[s].z();
      });
    }
    case ExpectationKind::kMaxContactForceBelow: {
      const std::string written = e.bodies.empty() ? std::string() : e.bodies.front();
      auto it = std::find(rec.contact_bodies.begin(), rec.contact_bodies.end(), written);
      if (it == rec.contact_bodies.end())
        it = std::find(rec.contact_bodies.begin(), rec.contact_bodies.end(),
                       BodyName(written, robot));
      const size_t nc = rec.contact_bodies.size();
      if (it == rec.contact_bodies.end() || nc == 0) return std::nullopt;
      const auto k = static_cast<size_t>(it - rec.contact_bodies.begin());
      return TimeOfLargest(rec, rec.contact_normal_force.size() / nc, [&](size_t s) {
        return std::abs(rec.contact_normal_force[s * nc + k]);
      });
    }
    case ExpectationKind::kComHeightAboveAtEnd:
      return rec.t.empty() ? std::nullopt : std::optional<double>(rec.t.back());
    case ExpectationKind::kHandsLandNearBip: {
      std::optional<double> first;
      for (const Metrics::Landing& l : m.landings)
        if (l.landed_s && (!first || *l.landed_s < *first)) first = l.landed_s;
      return first;
    }
  }
  return std::nullopt;
}

}  // namespace

MetricOptions MetricOptionsFor(const Scenario& scenario) {
  MetricOptions options;
  options.record_period_s = scenario.world.sim.record_period_s;
  return options;
}

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario,
                                                    const Recording& recording,
                                                    const RobotDescription* robot) {
  return EvaluateExpectations(scenario, recording,
                              ComputeMetrics(recording, MetricOptionsFor(scenario)), robot);
}

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario,
                                                    const Recording& recording,
                                                    const Metrics& metrics,
                                                    const RobotDescription* robot) {
  std::vector<ExpectationResult> results;
  for (const ExpectationSpec& e : scenario.expectations) {
    ExpectationResult r;
    r.kind = e.kind;
    r.text = e.text;
    r.file = e.where.file.empty() ? scenario.file : e.where.file;
    r.line = e.where.line;
    r.unit = e.unit;
    switch (e.kind) {
      case ExpectationKind::kNoJointLimitHit: r.unit.clear(); NoJointLimitHit(metrics, r); break;
      case ExpectationKind::kImuPeakBelow: r.unit = "m/s^2"; ImuPeakBelow(e, metrics, r); break;
      case ExpectationKind::kTorquesWithinLimits:
        r.unit.clear();
        TorquesWithinLimits(metrics, r);
        break;
      case ExpectationKind::kFallDetectedWithin:
        r.unit = "s";
        FallDetectedWithin(e, metrics, r);
        break;
      case ExpectationKind::kNoFallDetected: r.unit = "s"; NoFallDetected(metrics, r); break;
      case ExpectationKind::kFirstContactOn:
        r.unit = "s";
        FirstContactOn(e, metrics, robot, r);
        break;
      case ExpectationKind::kAtRestBy: r.unit = "s"; AtRestBy(e, metrics, r); break;
      case ExpectationKind::kAtRestAfterImpact:
        r.unit = "s";
        AtRestAfterImpact(e, metrics, r);
        break;
      case ExpectationKind::kNoFallSingularity: NoFallSingularity(e, metrics, r); break;
      case ExpectationKind::kMaxContactForceBelow:
        r.unit = "N";
        MaxContactForceBelow(e, recording, robot, r);
        break;
      case ExpectationKind::kComHeightAboveAtEnd:
        r.unit = "m";
        ComHeightAboveAtEnd(e, recording, r);
        break;
      case ExpectationKind::kFirstImpactWithin:
        r.unit = "s";
        FirstImpactWithin(e, metrics, r);
        break;
      case ExpectationKind::kHandsLandNearBip:
        r.unit = "m";
        HandsLandNearBip(e, metrics, r);
        break;
      case ExpectationKind::kKChatterBelow:
        r.unit.clear();
        KChatterBelow(e, metrics, r);
        break;
      case ExpectationKind::kQpFailuresBelow:
        r.unit.clear();
        QpFailuresBelow(e, metrics, r);
        break;
      case ExpectationKind::kAtRestAfterLastImpact:
        r.unit = "s";
        AtRestAfterLastImpact(e, metrics, r);
        break;
      case ExpectationKind::kComRiseBelow:
        r.unit = "m";
        ComRiseBelow(e, metrics, r);
        break;
    }
    r.time_s = VerdictTime(e, recording, metrics, robot);
    results.push_back(std::move(r));
  }
  return results;
}

bool AllPassed(const std::vector<ExpectationResult>& results) {
  return std::all_of(results.begin(), results.end(),
                     [](const ExpectationResult& r) { return r.passed; });
}

}  // namespace ukemi
