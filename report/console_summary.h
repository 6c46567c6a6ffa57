#pragma once
// The table `ukemi run` prints for a scenario: one row per expectation (✓/✗ or PASS/FAIL, text,
// measured, limit, line), then the key metrics and the verdict.
#include <string>

#include "report/run_report.h"

namespace ukemi {

/// `unicode`: ✓/✗ marks; otherwise the ASCII words PASS/FAIL.
std::string FormatConsoleSummary(const RunReport& report, bool unicode);

/// Whether stdout is a terminal whose locale (LC_ALL, LC_CTYPE, LANG) is UTF-8.
bool StdoutIsUtf8Terminal();

}  // namespace ukemi
