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
  std::string csv = "index";
  for (size_t k = 0; k < results.keys.size(); ++k)
    csv += "," + Quote(results.units[k].empty() ? results.keys[k]
                                                : results.keys[k] + " [" + results.units[k] + "]");
  csv += ",passed,exit_code,complete";
  for (const std::string& m : results.metric_keys) csv += "," + m;
  csv += "\n";
  for (const SweepRun& run : results.found) {
    const RunRecord& r = run.record;
    csv += std::to_string(r.index);
    for (const VariationValue& v : r.values)
      csv += "," + (std::isfinite(v.si) ? fmt::format("{}", v.si) : Quote(v.text));
    const bool complete = run.summary && run.summary->value("complete", false);
    csv += fmt::format(",{},{},{}", r.passed ? "true" : "false", r.exit_code,
                       complete ? "true" : "false");
    for (const std::string& m : results.metric_keys) {
      csv += ",";
      if (run.summary && run.summary->contains("metrics") && (*run.summary)["metrics"].contains(m))
        csv += Cell((*run.summary)["metrics"][m]);
    }
    csv += "\n";
  }
  WriteFileAtomically(path, csv);
}

std::string DescribeRunValues(const RunRecord& record) {
  std::string s;
  for (size_t k = 0; k < record.values.size(); ++k)
    s += (k ? ", " : "") + record.keys[k] + "=" + record.values[k].text;
  return s;
}

}  // namespace ukemi
