#include "report/compare_report.h"

#include "report/atomic_write.h"
#include "report/summary_json.h"

namespace ukemi {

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
