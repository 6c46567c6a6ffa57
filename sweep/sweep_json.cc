#include <cmath>

#include "report/atomic_write.h"
#include "sweep/sweep_outputs.h"

namespace ukemi {

namespace {

nlohmann::ordered_json Number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json Optional(const std::optional<double>& x) {
  return x ? Number(*x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void WriteSweepJson(const std::string& path, const SweepResults& results,
                    const std::vector<PushBoundary>& boundaries) {
  nlohmann::ordered_json j;
  size_t passed = 0;
  for (const SweepRun& r : results.found) passed += r.record.passed ? 1 : 0;
  j["scenario"] = results.scenario;
  j["sweep_id"] = results.sweep_id;
  j["runs"] = results.runs;
  j["finished"] = results.found.size();
  j["complete"] = results.complete();
  j["passed"] = passed;
  j["failed"] = results.found.size() - passed;
  j["missing_runs"] = results.missing_count;
  j["missing"] = nlohmann::ordered_json::array();
  for (const IndexRange& m : results.missing) j["missing"].push_back({m.first, m.last});
  j["keys"] = nlohmann::ordered_json::array();
  for (size_t k = 0; k < results.keys.size(); ++k)
    j["keys"].push_back({{"key", results.keys[k]}, {"unit", results.units[k]}});
  j["push_boundaries"] = nlohmann::ordered_json::array();
  for (const PushBoundary& b : boundaries)
    j["push_boundaries"].push_back({{"push", b.push},
                                    {"direction", b.direction},
                                    {"direction_rad", Number(b.direction_rad)},
                                    {"max_passed_N", Optional(b.max_passed_N)},
                                    {"min_failed_N", Optional(b.min_failed_N)}});
  // Streamed: the head, then each run's entry as it is read, in the layout dump(2) gives the
  // whole document (merge holds no summary.json but the one it writes).
  const auto dump = [](const nlohmann::ordered_json& v, const std::string& indent) {
    std::string text = v.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    for (size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 1))
      text.insert(at + 1, indent);
    return text;
  };
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "{\n";
    for (const auto& [key, value] : j.items())
      out << "  " << nlohmann::ordered_json(key).dump() << ": " << dump(value, "  ") << ",\n";
    out << "  \"results\": [";
    bool first = true;
    for (const SweepRun& run : results.found) {
      const RunRecord& r = run.record;
      const nlohmann::ordered_json summary = ReadRunSummary(run);
      nlohmann::ordered_json e;
      e["index"] = r.index;
      e["values"] = nlohmann::ordered_json::object();
      for (size_t k = 0; k < r.values.size(); ++k) e["values"][r.keys[k]] = r.values[k].text;
      e["si"] = nlohmann::ordered_json::object();
      for (size_t k = 0; k < r.values.size(); ++k) e["si"][r.keys[k]] = Number(r.values[k].si);
      e["passed"] = r.passed;
      e["exit_code"] = r.exit_code;
      if (summary.is_object()) {
        e["complete"] = summary.value("complete", false);
        if (summary.contains("expectations")) e["expectations"] = summary["expectations"];
        if (summary.contains("metrics")) e["metrics"] = summary["metrics"];
      } else {
        e["complete"] = false;
        e["messages"] = r.messages;
      }
      out << (first ? "\n    " : ",\n    ") << dump(e, "    ");
      first = false;
    }
    out << (first ? "]\n}\n" : "\n  ]\n}\n");
  });
}

}  // namespace ukemi
