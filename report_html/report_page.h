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

/// Writes ReportPageHtml to `path` atomically (report/atomic_write.h); throws on failure.
void WriteReportPage(const std::string& path, const std::string& title,
                     const std::vector<PageRun>& runs);

}  // namespace ukemi
