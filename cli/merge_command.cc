#include "cli/merge_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli/exit_status.h"
#include "sweep/push_boundary.h"
#include "sweep/sweep_maps.h"
#include "sweep/sweep_outputs.h"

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

ExitCode MergeSweep(const std::vector<std::string>& dirs, const std::string& out,
                    const std::string& metric, bool quiet) {
  std::string error;
  const std::optional<SweepResults> results = CollectSweepResults(dirs, error);
  if (!results) {
    PrintUsageError(error);
    return ExitCode::kInvalidInput;
  }
  const bool known = std::find(results->metric_keys.begin(), results->metric_keys.end(), metric) !=
                     results->metric_keys.end();
  if (!known && !results->metric_keys.empty()) {
    std::string list;
    for (const std::string& m : results->metric_keys) list += (list.empty() ? "" : ", ") + m;
    PrintUsageError("unknown metric '" + metric + "' for --metric (metrics: " + list + ")");
    return ExitCode::kInvalidInput;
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
    PrintToStderr(fmt::format("ukemi: error: cannot write the sweep outputs: {}\n", e.what()));
    return ExitCode::kRuntimeFailure;
  }
  ExitCode code = ExitCode::kOk;
  size_t passed = 0;
  for (const SweepRun& r : results->found) {
    passed += r.record.passed ? 1 : 0;
    code = WorseExitCode(code, static_cast<ExitCode>(r.record.exit_code));
  }
  std::printf("sweep '%s': %zu of %zu runs, %zu passed, %zu failed\n", results->scenario.c_str(),
              results->found.size(), results->runs, passed, results->found.size() - passed);
  for (const PushBoundary& b : boundaries)
    std::printf("  push %d%s: %s\n", b.push,
                b.direction.empty() ? "" : (" toward " + b.direction).c_str(), Boundary(b).c_str());
  if (!quiet) {
    std::string list;
    for (const std::string& f : files) list += (list.empty() ? "" : ", ") + f;
    std::printf("  outputs: %s/{%s}\n", out.c_str(), list.c_str());
  }
  std::fflush(stdout);
  if (!results->complete()) {
    PrintToStderr(fmt::format(
        "ukemi: error: the sweep is incomplete: {} of {} runs missing: {}\n"
        "  run the shards that hold them (or resume the interrupted sweep), then merge again\n",
        results->missing.size(), results->runs, Indices(results->missing)));
    code = WorseExitCode(code, ExitCode::kInvalidInput);
  }
  return code;
}

ExitCode MergeCommand(const CommandOptions& options) {
  const std::string out = options.out.empty() ? options.scenes.front() : options.out;
  return MergeSweep(options.scenes, out, options.metric, options.quiet);
}

}  // namespace ukemi
