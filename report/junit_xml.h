#pragma once
// junit.xml (docs/outputs.md): one <testsuite> per scenario file, one <testcase> per
// expectation; a failed expectation's message gives measured value, bound and file:line.
// A run that did not complete adds an erroring "simulation completes" case; a scenario that
// could not be read adds an erroring "scenario is valid" case carrying its diagnostics.
#include <string>
#include <vector>

#include "report/run_report.h"

namespace ukemi {

/// Escapes text for XML content (&, <, >, ", ') or, with `attribute`, for an attribute value
/// (also tab, LF, CR as character references); characters XML 1.0 forbids (other control
/// characters) become '?'.
std::string XmlEscape(const std::string& text, bool attribute = false);

/// A complete JUnit XML document with one suite per report, in the given order.
std::string JunitXml(const std::vector<RunReport>& reports);

/// Writes JunitXml(reports) to `path` atomically.
void WriteJunitXml(const std::string& path, const std::vector<RunReport>& reports);

}  // namespace ukemi
