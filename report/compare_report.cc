#include "report/compare_report.h"

#include "report/atomic_write.h"
#include "report/compare_table.h"
#include "report/summary_json.h"

namespace ukemi {

nlohmann::ordered_json CompareJson(const std::vector<CompareEntry>& entries,
                                   const std::vector<KneeStop>& knee) {
  const std::vector<TableRow> rows = StrategyTableRows(entries, knee);
  nlohmann::ordered_json j;
  j["scenario"] = entries.empty() ? std::string() : entries.front().report.scenario;
  j["file"] = entries.empty() ? std::string() : entries.front().report.file;
  j["runs"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < entries.size(); ++i) {
    const CompareEntry& e = entries[i];
    nlohmann::ordered_json run;
    run["strategy"] = e.report.strategy;
    run["out"] = e.out_dir;
    run["passed"] = e.report.passed();
    run["complete"] = e.report.complete;
    run["metrics"] = MetricsJson(e.report.metrics);
    run["table"] = nlohmann::ordered_json::object();
    for (const TableRow& row : rows) run["table"][row.first] = row.second[i];
    j["runs"].push_back(std::move(run));
  }
  return j;
}

void WriteCompareJson(const std::string& path, const std::vector<CompareEntry>& entries,
                      const std::vector<KneeStop>& knee) {
  WriteFileAtomically(
      path, CompareJson(entries, knee)
                    .dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) +
                "\n");
}

}  // namespace ukemi
