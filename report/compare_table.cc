#include "report/compare_table.h"

#include <cctype>

#include "report/format_value.h"
#include "report/text_table.h"

namespace ukemi {
namespace {

bool ContainsNoCase(const std::string& text, const std::string& part) {
  auto upper = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
  };
  return upper(text).find(upper(part)) != std::string::npos;
}

}  // namespace

std::optional<StopHit> FirstStopHit(const Recording& recording, const std::string& part) {
  std::optional<StopHit> first;
  for (const StopHit& hit : recording.stop_hits)
    if (ContainsNoCase(hit.joint, part) && (!first || hit.time_s < first->time_s)) first = hit;
  return first;
}

KneeStop KneeStopOf(const Recording& recording) {
  KneeStop k;
  for (const std::string& name : recording.joint_names)
    k.knee = k.knee || ContainsNoCase(name, "KNEE");
  if (k.knee) k.hit = FirstStopHit(recording, "KNEE");
  return k;
}

std::string FormatStrategyTable(const std::vector<CompareEntry>& entries,
                                const std::vector<KneeStop>& knee) {
  TextTable table;
  std::vector<std::string> header = {"strategy"};
  std::vector<std::string> imu = {"IMU peak"}, imu_z = {"IMU peak z"}, stop = {"knee stop hit"},
                           hits = {"joint limit hits"}, torque = {"max torque ratio"},
                           excursion = {"max excursion"}, impact = {"first impact"},
                           rest = {"rest time"}, passed = {"passed"};
  for (size_t i = 0; i < entries.size(); ++i) {
    const CompareEntry& e = entries[i];
    const Metrics& m = e.report.metrics;
    header.push_back(e.report.strategy);
    if (!e.report.input_error.empty()) {
      for (auto* row : {&imu, &imu_z, &stop, &hits, &torque, &excursion, &impact, &rest})
        row->push_back("-");
      passed.push_back("invalid");
      continue;
    }
    imu.push_back(FormatQuantity(m.imu_peak_mps2, "m/s^2"));
    imu_z.push_back(FormatQuantity(m.imu_peak_z_mps2, "m/s^2"));
    const KneeStop k = i < knee.size() ? knee[i] : KneeStop{};
    stop.push_back(!k.knee ? "-" : k.hit ? "yes at " + FormatQuantity(k.hit->time_s, "s") : "no");
    hits.push_back(std::to_string(m.joint_limit_hits));
    torque.push_back(FormatQuantity(m.max_torque_ratio, ""));
    excursion.push_back(m.max_joint_excursion_rad
                            ? FormatQuantity(m.max_joint_excursion_rad, "rad") + " " +
                                  m.max_excursion_joint
                            : "-");
    impact.push_back(FormatQuantity(m.first_impact_s, "s"));
    rest.push_back(FormatQuantity(m.rest_time_s, "s"));
    passed.push_back(!e.report.complete ? "incomplete" : e.report.passed() ? "yes" : "no");
  }
  for (auto* row :
       {&header, &imu, &imu_z, &stop, &hits, &torque, &excursion, &impact, &rest, &passed})
    table.AddRow(*row);
  return table.Format("  ");
}

}  // namespace ukemi
