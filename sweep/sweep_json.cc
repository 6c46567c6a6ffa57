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
  j["missing"] = results.missing;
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
  j["results"] = nlohmann::ordered_json::array();
  for (const SweepRun& run : results.found) {
    const RunRecord& r = run.record;
    nlohmann::ordered_json e;
    e["index"] = r.index;
    e["values"] = nlohmann::ordered_json::object();
    for (size_t k = 0; k < r.values.size(); ++k) e["values"][r.keys[k]] = r.values[k].text;
    e["si"] = nlohmann::ordered_json::object();
    for (size_t k = 0; k < r.values.size(); ++k) e["si"][r.keys[k]] = Number(r.values[k].si);
    e["passed"] = r.passed;
    e["exit_code"] = r.exit_code;
    if (run.summary) {
      e["complete"] = run.summary->value("complete", false);
      if (run.summary->contains("expectations")) e["expectations"] = (*run.summary)["expectations"];
      if (run.summary->contains("metrics")) e["metrics"] = (*run.summary)["metrics"];
    } else {
      e["complete"] = false;
      e["messages"] = r.messages;
    }
    j["results"].push_back(std::move(e));
  }
  WriteFileAtomically(
      path, j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
}

}  // namespace ukemi
