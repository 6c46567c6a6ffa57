#include "ukemi/sweep_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <exception>
#include <filesystem>

#include "sweep/push_boundary.h"
#include "sweep/sweep_maps.h"
#include "sweep/sweep_outputs.h"
#include "ukemi/exit_code.h"

namespace ukemi {
namespace fs = std::filesystem;

namespace {

std::string Indices(const std::vector<size_t>& v, size_t shown = 20) {
  std::string s;
  for (size_t i = 0; i < v.size() && i < shown; ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  if (v.size() > shown) s += fmt::format(", ... ({} in all)", v.size());
  return s;
}

std::string Boundary(const PushBoundary& b) {
  if (b.max_passed_N && b.min_failed_N)
    return fmt::format("passed up to {:g} N, failed from {:g} N", *b.max_passed_N, *b.min_failed_N);
  if (b.max_passed_N) return fmt::format("passed up to {:g} N (no run failed)", *b.max_passed_N);
  if (b.min_failed_N) return fmt::format("failed from {:g} N (none passed)", *b.min_failed_N);
  return "no run";
}

}  // namespace

MergeResult MergeSweep(const std::vector<std::string>& dirs, const std::string& out,
                       const std::string& metric) {
  MergeResult merged;
  merged.out_dir = out;
  std::string error;
  std::optional<SweepResults> results;
  try {
    results = CollectSweepResults(dirs, error);
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (!results) {
    merged.code = ExitCode::kInvalidInput;
    merged.error = error;
    return merged;
  }
  const bool known = std::find(results->metric_keys.begin(), results->metric_keys.end(), metric) !=
                     results->metric_keys.end();
  if (!known && !results->metric_keys.empty()) {
    std::string list;
    for (const std::string& m : results->metric_keys) list += (list.empty() ? "" : ", ") + m;
    merged.code = ExitCode::kInvalidInput;
    merged.error = "unknown metric '" + metric + "' for --metric (metrics: " + list + ")";
    return merged;
  }
  const std::vector<PushBoundary> boundaries = ComputePushBoundaries(*results);
  const fs::path dir(out);
  std::vector<std::string> files = {"sweep.csv", "sweep.json", "junit.xml"};
  try {
    WriteSweepCsv((dir / "sweep.csv").string(), *results);
    WriteSweepJson((dir / "sweep.json").string(), *results, boundaries);
    WriteSweepJunit((dir / "junit.xml").string(), *results);
    for (const std::string& png : WriteSweepMaps(out, *results, metric))
      files.push_back(fs::path(png).filename().string());
  } catch (const std::exception& e) {
    merged.code = ExitCode::kRuntimeFailure;
    merged.messages = fmt::format("error: cannot write the sweep outputs: {}\n", e.what());
    return merged;
  }
  merged.files = files;
  size_t passed = 0;
  for (const SweepRun& r : results->found) {
    passed += r.record.passed ? 1 : 0;
    merged.code = WorseExitCode(merged.code, static_cast<ExitCode>(r.record.exit_code));
  }
  merged.summary =
      fmt::format("sweep '{}': {} of {} runs, {} passed, {} failed\n", results->scenario,
                  results->found.size(), results->runs, passed, results->found.size() - passed);
  for (const PushBoundary& b : boundaries)
    merged.summary += fmt::format("  push {}{}: {}\n", b.push,
                                  b.direction.empty() ? "" : " toward " + b.direction, Boundary(b));
  if (!results->complete()) {
    merged.messages = fmt::format(
        "error: the sweep is incomplete: {} of {} runs missing: {}\n"
        "  run the shards that hold them (or resume the interrupted sweep), then merge again\n",
        results->missing.size(), results->runs, Indices(results->missing));
    merged.code = WorseExitCode(merged.code, ExitCode::kInvalidInput);
  }
  return merged;
}

}  // namespace ukemi
