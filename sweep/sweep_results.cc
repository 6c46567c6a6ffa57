#include "sweep/sweep_results.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace ukemi {

namespace fs = std::filesystem;

bool IsTimingMetric(const std::string& key) {
  return key == "realtime_factor" || key == "qp_solve_ms_median" || key == "qp_solve_ms_max" ||
         key == "control_tick_ms_median" || key == "control_tick_ms_max" || key == "controller_time_s";
}

namespace {

std::optional<nlohmann::ordered_json> ReadSummary(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::ordered_json::parse(text.str());
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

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
      run.summary = ReadSummary(folder / "summary.json");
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
  size_t next = 0;
  for (auto& [index, run] : runs) {
    while (next < index) out.missing.push_back(next++);
    next = index + 1;
    if (out.metric_keys.empty() && run.summary && run.summary->contains("metrics"))
      for (const auto& [key, value] : (*run.summary)["metrics"].items())
        if (!IsTimingMetric(key)) out.metric_keys.push_back(key);
    out.found.push_back(std::move(run));
  }
  while (next < out.runs) out.missing.push_back(next++);
  return out;
}

}  // namespace ukemi
