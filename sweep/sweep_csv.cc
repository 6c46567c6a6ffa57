#include <fmt/format.h>

#include <cmath>

#include "report/atomic_write.h"
#include "sweep/sweep_outputs.h"

namespace ukemi {

namespace {

std::string Quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string Cell(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmt::format("{}", v.get<double>());
  if (v.is_string()) return Quote(v.get<std::string>());
  if (v.is_array()) {
    std::string joined;
    for (const auto& e : v)
      joined += (joined.empty() ? "" : ";") + (e.is_string() ? e.get<std::string>() : e.dump());
    return Quote(joined);
  }
  return Quote(v.dump());
}

}  // namespace

void WriteSweepCsv(const std::string& path, const SweepResults& results) {
  // Streamed, a run at a time: merge holds no summary.json but the one it writes.
  WriteFileAtomically(path, [&results](std::ostream& out) {
    std::string header = "index";
    for (size_t k = 0; k < results.keys.size(); ++k)
      header +=
          "," + Quote(results.units[k].empty() ? results.keys[k]
                                               : results.keys[k] + " [" + results.units[k] + "]");
    header += ",passed,exit_code,complete";
    for (const std::string& m : results.metric_keys) header += "," + m;
    out << header << "\n";
    for (const SweepRun& run : results.found) {
      const RunRecord& r = run.record;
      const nlohmann::ordered_json summary = ReadRunSummary(run);
      std::string row = std::to_string(r.index);
      for (const VariationValue& v : r.values)
        row += "," + (std::isfinite(v.si) ? fmt::format("{}", v.si) : Quote(v.text));
      const bool complete = summary.is_object() && summary.value("complete", false);
      row += fmt::format(",{},{},{}", r.passed ? "true" : "false", r.exit_code,
                         complete ? "true" : "false");
      for (const std::string& m : results.metric_keys) {
        row += ",";
        if (summary.is_object() && summary.contains("metrics") && summary["metrics"].contains(m))
          row += Cell(summary["metrics"][m]);
      }
      out << row << "\n";
    }
  });
}

std::string DescribeRunValues(const RunRecord& record) {
  std::string s;
  for (size_t k = 0; k < record.values.size(); ++k)
    s += (k ? ", " : "") + record.keys[k] + "=" + record.values[k].text;
  return s;
}

}  // namespace ukemi
