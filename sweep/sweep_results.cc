#include "sweep/sweep_results.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace ukemi {

namespace fs = std::filesystem;

bool IsTimingMetric(const std::string& key) {
  return key == "realtime_factor" || key == "qp_solve_ms_median" || key == "qp_solve_ms_max" ||
         key == "control_tick_ms_median" || key == "control_tick_ms_max" || key == "controller_time_s";
}

namespace {

/// The text of `path`; false when it cannot be read.
bool ReadText(const fs::path& path, std::string& text) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  return !in.bad();
}

/// "" when `summary` is the summary.json of the run `record` describes, else what is wrong.
std::string CheckSummary(const nlohmann::ordered_json& summary, const RunRecord& record) {
  if (!summary.is_object())
    return "not a run summary (a JSON " + std::string(summary.type_name()) + ")";
  const auto scenario = summary.find("scenario");
  if (scenario == summary.end() || !scenario->is_string())
    return "not a run summary (no \"scenario\")";
  if (scenario->get<std::string>() != record.scenario)
    return "the summary of another scenario ('" + scenario->get<std::string>() +
           "'; run.json's is '" + record.scenario + "')";
  for (const char* key : {"passed", "complete"}) {
    const auto v = summary.find(key);
    if (v == summary.end() || !v->is_boolean())
      return std::string("not a run summary (no boolean \"") + key + "\")";
  }
  if (summary["passed"].get<bool>() != record.passed)
    return std::string("not this run's summary (it says passed: ") +
           (summary["passed"].get<bool>() ? "true" : "false") + ", run.json " +
           (record.passed ? "true" : "false") + ")";
  const auto metrics = summary.find("metrics");
  if (metrics == summary.end() || !metrics->is_object())
    return "not a run summary (no \"metrics\" object)";
  const auto expectations = summary.find("expectations");
  if (expectations == summary.end() || !expectations->is_array())
    return "not a run summary (no \"expectations\" array)";
  return "";
}

/// Parses `path`; throws std::runtime_error naming it when it cannot.
nlohmann::ordered_json ParseSummary(const fs::path& path) {
  std::string text;
  if (!ReadText(path, text)) throw std::runtime_error(path.string() + ": cannot be read");
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": truncated or not JSON (" + e.what() + ")");
  }
}

}  // namespace

nlohmann::ordered_json ReadRunSummary(const SweepRun& run) {
  if (!run.has_summary) return nullptr;
  return ParseSummary(fs::path(run.folder) / "summary.json");
}

std::optional<SweepResults> CollectSweepResults(const std::vector<std::string>& dirs,
                                                std::string& error) {
  SweepResults out;
  std::map<size_t, SweepRun> runs;
  std::string first_dir;
  for (const std::string& dir : dirs) {
    const fs::path root = fs::path(dir) / "runs";
    std::error_code ec;
    if (!fs::is_directory(root, ec)) continue;
    std::vector<fs::path> folders;
    for (const fs::directory_entry& e : fs::directory_iterator(root, ec)) {
      // runs/<index> only: not a run folder being written (runs/<index>.tmp.<pid>).
      const std::string name = e.path().filename().string();
      if (e.is_directory() && !name.empty() &&
          name.find_first_not_of("0123456789") == std::string::npos)
        folders.push_back(e.path());
    }
    std::sort(folders.begin(), folders.end());
    for (const fs::path& folder : folders) {
      const fs::path record_path = folder / "run.json";
      if (!fs::exists(record_path)) continue;  // Interrupted before the run finished.
      std::optional<RunRecord> r = ReadRunRecord(record_path.string(), error);
      if (!r) return std::nullopt;
      if (folder.filename().string() != std::to_string(r->index)) {
        error = record_path.string() + ": the record of run " + std::to_string(r->index) +
                ", in the folder of run " + folder.filename().string();
        return std::nullopt;
      }
      if (!r->finished()) continue;
      if (out.sweep_id.empty()) {
        out.sweep_id = r->sweep_id;
        out.scenario = r->scenario;
        out.runs = r->runs;
        out.keys = r->keys;
        out.units = r->units;
        first_dir = dir;
      } else if (r->sweep_id != out.sweep_id || r->runs != out.runs || r->keys != out.keys) {
        error = "refusing to merge different sweeps: " + record_path.string() + " is of sweep " +
                r->sweep_id + " ('" + r->scenario + "', " + std::to_string(r->runs) + " runs), " +
                first_dir + " of sweep " + out.sweep_id + " ('" + out.scenario + "', " +
                std::to_string(out.runs) + " runs)";
        return std::nullopt;
      }
      if (runs.count(r->index)) continue;
      SweepRun run;
      run.folder = folder.string();
      const fs::path summary_path = folder / "summary.json";
      // A verdict (exit code 0 or 1) comes with a summary. An invalid scenario (2) was never
      // simulated and has none; a runtime failure (3) may have none (its outputs could not be
      // written).
      run.has_summary = r->exit_code == 0 || r->exit_code == 1 || fs::exists(summary_path);
      if (run.has_summary) {
        try {
          const nlohmann::ordered_json summary = ParseSummary(summary_path);
          const std::string wrong = CheckSummary(summary, *r);
          if (!wrong.empty()) throw std::runtime_error(summary_path.string() + ": " + wrong);
          if (out.metric_keys.empty())
            for (const auto& [key, value] : summary["metrics"].items())
              if (!IsTimingMetric(key)) out.metric_keys.push_back(key);
        } catch (const std::exception& e) {
          error = !fs::exists(summary_path)
                      ? summary_path.string() + ": missing (run.json gives the run a verdict)"
                      : e.what();
          return std::nullopt;
        }
      }
      run.record = std::move(*r);
      runs.emplace(run.record.index, std::move(run));
    }
  }
  if (out.sweep_id.empty()) {
    std::string list;
    for (const std::string& d : dirs) list += (list.empty() ? "" : ", ") + d;
    error = "no finished sweep runs in " + list + " (looked for runs/<index>/run.json)";
    return std::nullopt;
  }
  const auto add_missing = [&out](size_t first, size_t end) {
    if (first >= end) return;
    out.missing.push_back({first, end - 1});
    out.missing_count += end - first;
  };
  size_t next = 0;
  for (auto& [index, run] : runs) {
    add_missing(next, index);
    next = index + 1;
    out.found.push_back(std::move(run));
  }
  add_missing(next, out.runs);
  return out;
}

}  // namespace ukemi
