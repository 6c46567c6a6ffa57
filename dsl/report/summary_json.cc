#include "dsl/report/summary_json.h"

#include <cmath>

#include "dsl/report/atomic_write.h"

namespace ukemi {
namespace {

nlohmann::ordered_json Optional(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

}  // namespace

nlohmann::ordered_json ExpectationJson(const ExpectationResult& r) {
  nlohmann::ordered_json j;
  j["text"] = r.text;
  j["line"] = r.line;
  j["passed"] = r.passed;
  j["measured"] = Optional(r.measured);
  if (r.limit_low)
    j["limit"] = nlohmann::ordered_json::array({Optional(r.limit_low), Optional(r.limit)});
  else
    j["limit"] = Optional(r.limit);
  j["unit"] = r.unit;
  return j;
}

nlohmann::ordered_json MetricsJson(const Metrics& m) {
  nlohmann::ordered_json j;
  j["imu_peak_mps2"] = Optional(m.imu_peak_mps2);
  j["imu_peak_z_mps2"] = Optional(m.imu_peak_z_mps2);
  j["joint_limit_hits"] = m.joint_limit_hits;
  j["joints_at_limit"] = m.joints_at_limit;
  j["fall_detected_s"] = Optional(m.fall_detected_s);
  j["first_impact_s"] = Optional(m.first_impact_s);
  j["first_impact_bodies"] = m.first_impact_bodies;
  j["max_torque_ratio"] = Optional(m.max_torque_ratio);
  j["final_com_speed_mps"] = Optional(m.final_com_speed_mps);
  j["rest_time_s"] = Optional(m.rest_time_s);
  j["min_singularity_angle_deg"] = Optional(m.min_singularity_angle_deg);
  j["control_ticks"] = m.control_ticks;
  j["qp_solve_ms_median"] = Optional(m.qp_solve_ms_median);
  j["qp_solve_ms_max"] = Optional(m.qp_solve_ms_max);
  j["realtime_factor"] = Optional(m.realtime_factor);
  return j;
}

nlohmann::ordered_json SummaryJson(const RunReport& report) {
  nlohmann::ordered_json j;
  j["scenario"] = report.scenario;
  j["file"] = report.file;
  j["strategy"] = report.strategy;
  j["passed"] = report.passed();
  j["complete"] = report.complete;
  j["sim_time_s"] = report.sim_time_s;
  j["wall_time_s"] = report.wall_time_s;
  j["expectations"] = nlohmann::ordered_json::array();
  for (const ExpectationResult& r : report.expectations) j["expectations"].push_back(ExpectationJson(r));
  j["metrics"] = MetricsJson(report.metrics);
  return j;
}

void WriteSummaryJson(const std::string& path, const RunReport& report) {
  WriteFileAtomically(path, SummaryJson(report).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
}

}  // namespace ukemi
