#include "report/junit_xml.h"

#include <fmt/format.h>

#include "report/atomic_write.h"
#include "report/format_value.h"
#include "report/junit_document.h"
#include "report/slug.h"

namespace ukemi {
namespace {

struct SuiteCounts {
  int tests = 0, failures = 0, errors = 0;
};

SuiteCounts Count(const RunReport& r) {
  SuiteCounts c;
  for (const ExpectationResult& e : r.expectations) {
    ++c.tests;
    if (!e.passed) ++c.failures;
  }
  if (!r.input_error.empty() || !r.complete) {
    ++c.tests;
    ++c.errors;
  }
  return c;
}

JunitSuite Suite(const RunReport& r) {
  const SuiteCounts c = Count(r);
  const std::string classname = "ukemi." + Slugify(r.scenario);
  JunitSuite suite;
  suite.attributes = {{"name", r.scenario},
                      {"file", r.file},
                      {"tests", std::to_string(c.tests)},
                      {"failures", std::to_string(c.failures)},
                      {"errors", std::to_string(c.errors)},
                      {"skipped", "0"},
                      {"time", fmt::format("{:.3f}", r.wall_time_s)}};
  suite.properties = {{"strategy", r.strategy}};
  if (!r.input_error.empty()) {
    suite.cases.push_back(
        {{{"name", "scenario is valid"}, {"classname", classname}, {"file", r.file}},
         JunitOutcome{JunitOutcome::Kind::kError,
                      {{"type", "invalid input"}, {"message", "invalid scenario: " + r.file}},
                      r.input_error}});
  }
  for (const ExpectationResult& e : r.expectations) {
    JunitCase test{{{"name", e.text},
                    {"classname", classname},
                    {"file", e.file},
                    {"line", std::to_string(e.line)}},
                   std::nullopt};
    if (!e.passed) {
      test.outcome =
          JunitOutcome{JunitOutcome::Kind::kFailure,
                       {{"type", "expectation"},
                        {"message", fmt::format("measured {}, limit {} ({}:{})", FormatMeasured(e),
                                                FormatLimit(e), e.file, e.line)}},
                       fmt::format("{}:{}: expect {}: {}", e.file, e.line, e.text, e.detail)};
    }
    suite.cases.push_back(std::move(test));
  }
  if (r.input_error.empty() && !r.complete) {
    suite.cases.push_back(
        {{{"name", "simulation completes"}, {"classname", classname}, {"file", r.file}},
         JunitOutcome{JunitOutcome::Kind::kError,
                      {{"type", "runtime failure"},
                       {"message", r.failure.empty() ? "incomplete run" : r.failure}},
                      fmt::format("stopped at t = {:.4g} s", r.sim_time_s)}});
  }
  return suite;
}

}  // namespace

std::string JunitXml(const std::vector<RunReport>& reports) {
  SuiteCounts total;
  double time = 0;
  JunitDocument document;
  for (const RunReport& r : reports) {
    const SuiteCounts c = Count(r);
    total.tests += c.tests;
    total.failures += c.failures;
    total.errors += c.errors;
    time += r.wall_time_s;
    document.suites.push_back(Suite(r));
  }
  document.attributes = {{"name", "ukemi"},
                         {"tests", std::to_string(total.tests)},
                         {"failures", std::to_string(total.failures)},
                         {"errors", std::to_string(total.errors)},
                         {"time", fmt::format("{:.3f}", time)}};
  return JunitText(document);
}

void WriteJunitXml(const std::string& path, const std::vector<RunReport>& reports) {
  WriteFileAtomically(path, JunitXml(reports));
}

}  // namespace ukemi
