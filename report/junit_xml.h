#pragma once
// junit.xml (docs/outputs.md): one <testsuite> per scenario file, one <testcase> per
// expectation; a failed expectation's message gives measured value, bound and file:line.
// A run that did not complete adds an erroring "simulation completes" case; a scenario that
// could not be read adds an erroring "scenario is valid" case carrying its diagnostics. Written
// by the JUnit writer (junit_document.h), escaped by XmlRules::kStrict.
#include <string>
#include <vector>

#include "report/run_report.h"

namespace ukemi {

/// A complete JUnit XML document with one suite per report, in the given order.
std::string JunitXml(const std::vector<RunReport>& reports);

/// Writes JunitXml(reports) to `path` atomically.
void WriteJunitXml(const std::string& path, const std::vector<RunReport>& reports);

}  // namespace ukemi
