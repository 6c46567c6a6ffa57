#include "dsl/report/compare_report.h"

#include "dsl/report/atomic_write.h"
#include "dsl/report/format_value.h"
#include "dsl/report/summary_json.h"
#include "dsl/report/text_table.h"

namespace ukemi {

std::string FormatCompareTable(const std::vector<CompareEntry>& entries) {
  TextTable table;
  std::vector<std::string> header = {"strategy"};
  std::vector<std::string> imu = {"IMU peak"}, hits = {"joint limit hits"},
                           torque = {"max torque ratio"}, impact = {"first impact"},
                           rest = {"rest time"}, passed = {"passed"};
  for (const CompareEntry& e : entries) {
    const Metrics& m = e.report.metrics;
    header.push_back(e.report.strategy);
    if (!e.report.input_error.empty()) {
      for (auto* row : {&imu, &hits, &torque, &impact, &rest}) row->push_back("-");
      passed.push_back("invalid");
      continue;
    }
    imu.push_back(FormatQuantity(m.imu_peak_mps2, "m/s^2"));
    hits.push_back(std::to_string(m.joint_limit_hits));
    torque.push_back(FormatQuantity(m.max_torque_ratio, ""));
    impact.push_back(FormatQuantity(m.first_impact_s, "s"));
    rest.push_back(FormatQuantity(m.rest_time_s, "s"));
    passed.push_back(!e.report.complete ? "incomplete" : e.report.passed() ? "yes" : "no");
  }
  for (auto* row : {&header, &imu, &hits, &torque, &impact, &rest, &passed}) table.AddRow(*row);
  return table.Format("  ");
}

nlohmann::ordered_json CompareJson(const std::vector<CompareEntry>& entries) {
  nlohmann::ordered_json j;
  j["scenario"] = entries.empty() ? std::string() : entries.front().report.scenario;
  j["file"] = entries.empty() ? std::string() : entries.front().report.file;
  j["runs"] = nlohmann::ordered_json::array();
  for (const CompareEntry& e : entries) {
    nlohmann::ordered_json run;
    run["strategy"] = e.report.strategy;
    run["out"] = e.out_dir;
    run["passed"] = e.report.passed();
    run["complete"] = e.report.complete;
    run["metrics"] = MetricsJson(e.report.metrics);
    j["runs"].push_back(std::move(run));
  }
  return j;
}

void WriteCompareJson(const std::string& path, const std::vector<CompareEntry>& entries) {
  WriteFileAtomically(
      path, CompareJson(entries).dump(2, ' ', false,
                                      nlohmann::ordered_json::error_handler_t::replace) +
                "\n");
}

}  // namespace ukemi
