#include "report/compare_table.h"

#include <algorithm>

#include "report/format_value.h"
#include "report/text_table.h"

namespace ukemi {

std::optional<StopHit> FirstStopHit(const Recording& recording,
                                    const std::vector<std::string>& joints) {
  std::optional<StopHit> first;
  for (const StopHit& hit : recording.stop_hits)
    if (std::find(joints.begin(), joints.end(), hit.joint) != joints.end() &&
        (!first || hit.time_s < first->time_s))
      first = hit;
  return first;
}

KneeStop KneeStopOf(const Recording& recording, const JointRoles& roles) {
  KneeStop k;
  std::vector<std::string> knees;
  for (const std::string& knee : roles.knee)
    if (!knee.empty() && std::find(recording.joint_names.begin(), recording.joint_names.end(),
                                   knee) != recording.joint_names.end())
      knees.push_back(knee);
  k.knee = !knees.empty();
  if (k.knee) k.hit = FirstStopHit(recording, knees);
  return k;
}

std::vector<TableRow> StrategyTableRows(const std::vector<CompareEntry>& entries,
                                        const std::vector<KneeStop>& knee) {
  std::vector<TableRow> rows = {{"fall detected", {}},
                                {"IMU peak", {}},
                                {"IMU peak z", {}},
                                {"knee stop hit", {}},
                                {"joint limit hits", {}},
                                {"max torque ratio", {}},
                                {"max excursion", {}},
                                {"K chatter", {}},
                                {"first impact", {}},
                                {"least singularity angle", {}},
                                {"rest time", {}},
                                {"QP solves", {}},
                                {"QP failures", {}},
                                {"QP relaxed", {}},
                                {"passed", {}}};
  for (size_t i = 0; i < entries.size(); ++i) {
    const CompareEntry& e = entries[i];
    const Metrics& m = e.report.metrics;
    if (!e.report.input_error.empty()) {
      for (size_t r = 0; r + 1 < rows.size(); ++r) rows[r].second.push_back("-");
      rows.back().second.push_back("invalid");
      continue;
    }
    const KneeStop k = i < knee.size() ? knee[i] : KneeStop{};
    const bool no_qp = m.qp_backend.empty() && m.qp_solves == 0;  // No QP ran (`none`).
    const std::vector<std::string> cells = {
        m.fall_detected_s ? "yes at " + FormatQuantity(m.fall_detected_s, "s") : "no",
        FormatQuantity(m.imu_peak_mps2, "m/s^2"),
        FormatQuantity(m.imu_peak_z_mps2, "m/s^2"),
        !k.knee ? "-"
        : k.hit ? "yes at " + FormatQuantity(k.hit->time_s, "s")
                : "no",
        std::to_string(m.joint_limit_hits),
        FormatQuantity(m.max_torque_ratio, ""),
        m.max_joint_excursion_rad
            ? FormatQuantity(m.max_joint_excursion_rad, "rad") + " " + m.max_excursion_joint
            : "-",
        m.k_chatter ? FormatQuantity(m.k_chatter, "") + " " + m.k_chatter_joint : "-",
        FormatQuantity(m.first_impact_s, "s"),
        FormatQuantity(m.min_singularity_angle_deg, "deg"),
        FormatQuantity(m.rest_time_s, "s"),
        no_qp ? "-" : std::to_string(m.qp_solves),
        no_qp ? "-" : std::to_string(m.qp_failures),
        no_qp ? "-" : std::to_string(m.qp_relaxed),
        !e.report.complete  ? "incomplete"
        : e.report.passed() ? "yes"
                            : "no"};
    for (size_t r = 0; r < rows.size(); ++r) rows[r].second.push_back(cells[r]);
  }
  return rows;
}

std::string FormatStrategyTable(const std::vector<CompareEntry>& entries,
                                const std::vector<KneeStop>& knee) {
  TextTable table;
  std::vector<std::string> header = {"strategy"};
  for (const CompareEntry& e : entries) header.push_back(e.report.strategy);
  table.AddRow(header);
  for (const TableRow& row : StrategyTableRows(entries, knee)) {
    std::vector<std::string> cells = {row.first};
    cells.insert(cells.end(), row.second.begin(), row.second.end());
    table.AddRow(cells);
  }
  return table.Format("  ");
}

}  // namespace ukemi
