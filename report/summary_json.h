#pragma once
// summary.json (DESIGN.md §3, docs/outputs.md): keys in a fixed order, null where not applicable.
#include <nlohmann/json.hpp>
#include <string>

#include "expect/expectation_result.h"
#include "expect/metrics.h"
#include "report/run_report.h"

namespace ukemi {

/// {"scenario", "file", "strategy", "passed", "complete", "sim_time_s", "wall_time_s",
///  "expectations": [...], "metrics": {...}}.
nlohmann::ordered_json SummaryJson(const RunReport& report);

/// {"text", "line", "passed", "measured", "limit", "unit"}; `limit` is [low, high] for an
/// interval expectation, null when there is no bound.
nlohmann::ordered_json ExpectationJson(const ExpectationResult& result);

/// The metrics object of summary.json, in DESIGN.md §3 order (SI units; null: not applicable).
nlohmann::ordered_json MetricsJson(const Metrics& metrics);

/// The "robot" section: each joint's armature and its source, the joints without, the inertias
/// `repair inertia` changed (docs/outputs.md).
nlohmann::ordered_json RobotJson(const RobotReport& robot);

/// Writes SummaryJson(report) to `path` atomically (2-space indent, trailing newline).
void WriteSummaryJson(const std::string& path, const RunReport& report);

}  // namespace ukemi
