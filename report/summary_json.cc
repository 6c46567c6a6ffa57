#include "report/summary_json.h"

#include <cmath>

#include "report/atomic_write.h"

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
  j["first_impact_peak_force_n"] = Optional(m.first_impact_peak_force_n);
  j["last_impact_s"] = Optional(m.last_impact_s);
  j["com_rise_after_last_impact_m"] = Optional(m.com_rise_after_last_impact_m);
  j["max_torque_ratio"] = Optional(m.max_torque_ratio);
  j["max_joint_excursion_rad"] = Optional(m.max_joint_excursion_rad);
  j["max_excursion_joint"] = m.max_excursion_joint;
  j["k_chatter"] = Optional(m.k_chatter);
  j["k_chatter_joint"] = m.k_chatter_joint;
  j["final_com_speed_mps"] = Optional(m.final_com_speed_mps);
  j["rest_time_s"] = Optional(m.rest_time_s);
  j["min_singularity_angle_deg"] = Optional(m.min_singularity_angle_deg);
  j["control_ticks"] = m.control_ticks;
  j["qp_solve_ms_median"] = Optional(m.qp_solve_ms_median);
  j["qp_solve_ms_max"] = Optional(m.qp_solve_ms_max);
  j["realtime_factor"] = Optional(m.realtime_factor);
  j["qp_solves"] = m.qp_solves;
  j["qp_failures"] = m.qp_failures;
  j["qp_relaxed"] = m.qp_relaxed;
  j["control_tick_ms_median"] = Optional(m.control_tick_ms_median);
  j["control_tick_ms_max"] = Optional(m.control_tick_ms_max);
  j["controller_time_s"] = Optional(m.controller_time_s);
  j["qp_backend"] = m.qp_backend.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.qp_backend);
  j["fall_type"] = m.fall_type.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.fall_type);
  auto vec = [](const Eigen::Vector3d& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); };
  j["landings"] = nlohmann::ordered_json::array();
  for (const Metrics::Landing& l : m.landings) {
    nlohmann::ordered_json e;
    e["limb"] = l.limb;
    e["body"] = l.body;
    e["surface"] = l.surface;
    e["bip"] = vec(l.bip);
    e["chosen_s"] = l.chosen_s;
    e["landed"] = l.landed ? vec(*l.landed) : nlohmann::ordered_json(nullptr);
    e["landed_s"] = Optional(l.landed_s);
    e["landed_surface"] = l.landed_surface.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(l.landed_surface);
    e["distance_m"] = Optional(l.distance_m);
    j["landings"].push_back(e);
  }
  return j;
}

nlohmann::ordered_json RobotJson(const RobotReport& robot) {
  nlohmann::ordered_json j;
  auto vec = [](const Eigen::Vector3d& v) {
    return nlohmann::ordered_json::array({v.x(), v.y(), v.z()});
  };
  j["armature"] = nlohmann::ordered_json::array();
  for (const RobotReport::JointArmature& a : robot.armature)
    j["armature"].push_back({{"joint", a.joint},
                             {"armature", a.armature},
                             {"source", a.source.empty() ? nlohmann::ordered_json(nullptr)
                                                         : nlohmann::ordered_json(a.source)}});
  j["joints_without_armature"] = robot.JointsWithoutArmature();
  j["inertia_repairs"] = nlohmann::ordered_json::array();
  for (const InertiaRepair& r : robot.inertia_repairs)
    j["inertia_repairs"].push_back({{"link", r.link},
                                    {"reason", r.reason},
                                    {"moments_before", vec(r.before)},
                                    {"moments_after", vec(r.after)},
                                    {"max_change", r.max_change}});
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
  j["controller_events"] = nlohmann::ordered_json::array();
  for (const RunReport::ControllerEvent& e : report.controller_events)
    j["controller_events"].push_back({{"t", e.time_s}, {"what", e.what}});
  j["robot"] = RobotJson(report.robot);
  return j;
}

void WriteSummaryJson(const std::string& path, const RunReport& report) {
  WriteFileAtomically(path, SummaryJson(report).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
}

}  // namespace ukemi
