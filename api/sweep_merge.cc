#include "ukemi/sweep_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "report_html/report_page.h"
#include "sweep/push_boundary.h"
#include "sweep/sweep_maps.h"
#include "sweep/sweep_outputs.h"
#include "ukemi/exit_code.h"

namespace ukemi {
namespace fs = std::filesystem;

namespace {

/// "1, 2, 5 to 9, ..." : the first `shown` missing indices, ranges of more than two as "A to B".
std::string Indices(const std::vector<IndexRange>& ranges, size_t shown = 20) {
  std::string s;
  size_t listed = 0;
  for (const IndexRange& r : ranges) {
    if (listed >= shown) {
      s += ", ...";
      break;
    }
    if (!s.empty()) s += ", ";
    if (r.size() > 2) {
      s += fmt::format("{} to {}", r.first, r.last);
      listed += 2;
    } else {
      s += r.size() == 1 ? std::to_string(r.first) : fmt::format("{}, {}", r.first, r.last);
      listed += r.size();
    }
  }
  return s;
}

std::string Boundary(const PushBoundary& b) {
  if (b.max_passed_N && b.min_failed_N)
    return fmt::format("passed up to {:g} N, failed from {:g} N", *b.max_passed_N, *b.min_failed_N);
  if (b.max_passed_N) return fmt::format("passed up to {:g} N (no run failed)", *b.max_passed_N);
  if (b.min_failed_N) return fmt::format("failed from {:g} N (none passed)", *b.min_failed_N);
  return "no run";
}

/// summary.json's metrics that are not numbers: a map of one would be all grey.
const std::vector<std::string>& NonNumericMetrics() {
  static const std::vector<std::string> kNames = {
      "joints_at_limit", "first_impact_bodies", "max_excursion_joint",
      "k_chatter_joint", "qp_backend",          "fall_type",
      "landings"};
  return kNames;
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

const std::vector<std::string>& MapMetrics() {
  static const std::vector<std::string> kNames = {
      "imu_peak_mps2",    "imu_peak_z_mps2",
      "joint_limit_hits", "fall_detected_s",
      "first_impact_s",   "first_impact_peak_force_n",
      "last_impact_s",    "com_rise_after_last_impact_m",
      "max_torque_ratio", "max_joint_excursion_rad",
      "k_chatter",        "final_com_speed_mps",
      "rest_time_s",      "min_singularity_angle_deg",
      "control_ticks",    "qp_solves",
      "qp_failures",      "qp_relaxed"};
  return kNames;
}

std::string CheckMapMetric(const std::string& metric) {
  if (Contains(MapMetrics(), metric)) return "";
  std::string list;
  for (const std::string& m : MapMetrics()) list += (list.empty() ? "" : ", ") + m;
  if (Contains(NonNumericMetrics(), metric))
    return "metric '" + metric +
           "' is not a number: a map needs a numeric metric (numeric metrics: " + list + ")";
  if (IsTimingMetric(metric))
    return "metric '" + metric +
           "' is a wall-clock timing, different in every run, which sweep.csv leaves out (numeric "
           "metrics: " +
           list + ")";
  return "unknown metric '" + metric + "' for --metric (numeric metrics: " + list + ")";
}

namespace {

/// The sweep page's data (report_html/report_page.h WriteSweepPage): each finished run's values,
/// verdict, metric and the file its cell links to, relative to `out`.
nlohmann::ordered_json SweepPageData(const SweepResults& results, const std::string& out,
                                     const std::string& metric) {
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const SweepRun& r : results.found) {
    nlohmann::ordered_json values = nlohmann::ordered_json::array(),
                           texts = nlohmann::ordered_json::array();
    for (const VariationValue& v : r.record.values) {
      values.push_back(std::isfinite(v.si) ? nlohmann::ordered_json(v.si) : nullptr);
      texts.push_back(v.text);
    }
    nlohmann::ordered_json value = nullptr;
    if (r.has_summary) {
      const nlohmann::ordered_json summary = ReadRunSummary(r);
      if (summary.contains("metrics") && summary["metrics"].contains(metric) &&
          summary["metrics"][metric].is_number())
        value = summary["metrics"][metric];
    }
    const fs::path folder(r.folder);
    std::error_code ec;
    const char* page = fs::exists(folder / "report.html", ec) ? "report.html" : "summary.json";
    const std::string link =
        r.has_summary ? (fs::path(r.folder).lexically_relative(out) / page).generic_string() : "";
    runs.push_back({{"index", r.record.index},
                    {"values", values},
                    {"texts", texts},
                    {"passed", r.record.passed},
                    {"code", r.record.exit_code},
                    {"metric", value},
                    {"link", link}});
  }
  return {{"scenario", results.scenario}, {"keys", results.keys},
          {"units", results.units},       {"metric", metric},
          {"runs", results.runs},         {"found", runs}};
}

}  // namespace

MergeResult MergeSweep(const std::vector<std::string>& dirs, const std::string& out,
                       const std::string& metric, bool report) {
  MergeResult merged;
  merged.out_dir = out;
  merged.error = CheckMapMetric(metric);
  if (!merged.error.empty()) {
    merged.code = ExitCode::kInvalidInput;
    return merged;
  }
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
  if (!Contains(results->metric_keys, metric) && !results->metric_keys.empty()) {
    // Runs written by a build that did not have this metric yet.
    std::string list;
    for (const std::string& m : results->metric_keys)
      if (Contains(MapMetrics(), m)) list += (list.empty() ? "" : ", ") + m;
    merged.code = ExitCode::kInvalidInput;
    merged.error = "the runs have no metric '" + metric + "' for --metric (theirs: " + list + ")";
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
    if (report) {
      WriteSweepPage((dir / "report.html").string(), "sweep: " + results->scenario,
                     SweepPageData(*results, out, metric));
      files.push_back("report.html");
    }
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
        results->missing_count, results->runs, Indices(results->missing));
    merged.code = WorseExitCode(merged.code, ExitCode::kInvalidInput);
  }
  return merged;
}

}  // namespace ukemi
