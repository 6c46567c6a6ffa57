#pragma once
// report.html (docs/outputs.md "The report"): one self-contained page, opened from file:// with
// no network, holding a run's verdicts, metrics, events, landings, plots and 3D replay, or
// several runs of one scenario side by side (`ukemi compare`). The scripts are inlined
// (page_assets.h) and the data is one JSON object (page_data.h).
#include <string>
#include <vector>

#include "report_html/page_data.h"

namespace ukemi {

/// The page of `runs` (one: a run's page; several: a comparison, plots overlaid and replays
/// on one scrubber), titled `title`.
std::string ReportPageHtml(const std::string& title, const std::vector<PageRun>& runs);

/// The page of a sweep: `sweep` is {"scenario", "keys", "units" (SI, per key), "metric", "runs"
/// (in the sweep), "found": [{"index", "values" (SI, per key), "texts" (as written), "passed",
/// "code", "metric" (its value or null), "link" (relative to the page)}]}. The map is polar when
/// a key is a push's direction and another is numeric (direction × magnitude), else a grid.
std::string SweepPageHtml(const std::string& title, const nlohmann::ordered_json& sweep);

/// Writes SweepPageHtml to `path` atomically; throws on failure.
void WriteSweepPage(const std::string& path, const std::string& title,
                    const nlohmann::ordered_json& sweep);

/// Writes ReportPageHtml to `path` atomically (report/atomic_write.h); throws on failure.
void WriteReportPage(const std::string& path, const std::string& title,
                     const std::vector<PageRun>& runs);

}  // namespace ukemi
