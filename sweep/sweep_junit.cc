#include "report/atomic_write.h"
#include "report/junit_document.h"
#include "report/slug.h"
#include "sweep/sweep_outputs.h"

namespace ukemi {

namespace {

/// The failed expectations of a run, one per line.
std::string FailedExpectations(const SweepRun& run) {
  std::string text;
  if (!run.summary || !run.summary->contains("expectations")) return text;
  for (const auto& e : (*run.summary)["expectations"])
    if (!e.value("passed", true))
      text += "expect " + e.value("text", std::string()) + " (line " +
              std::to_string(e.value("line", 0)) + "): measured " + e["measured"].dump() + "\n";
  return text;
}

}  // namespace

void WriteSweepJunit(const std::string& path, const SweepResults& results) {
  size_t failures = 0, errors = results.missing.size();
  const std::string classname = "sweep." + Slugify(results.scenario);
  JunitSuite suite;
  for (const SweepRun& run : results.found) {
    const RunRecord& r = run.record;
    JunitCase test{{{"classname", classname},
                    {"name", "run " + std::to_string(r.index) + ": " + DescribeRunValues(r)}},
                   std::nullopt};
    if (!r.passed && r.exit_code == 1) {
      ++failures;
      test.outcome = JunitOutcome{JunitOutcome::Kind::kFailure,
                                  {{"message", "expectation failed"}},
                                  FailedExpectations(run)};
    } else if (!r.passed) {
      ++errors;
      test.outcome =
          JunitOutcome{JunitOutcome::Kind::kError,
                       {{"message", r.exit_code == 2 ? "invalid scenario" : "runtime failure"}},
                       r.messages};
    }
    suite.cases.push_back(std::move(test));
  }
  for (size_t index : results.missing) {
    suite.cases.push_back({{{"classname", classname}, {"name", "run " + std::to_string(index)}},
                           JunitOutcome{JunitOutcome::Kind::kError,
                                        {{"message", "missing: the run has no results"}},
                                        std::nullopt}});
  }
  const std::string tests = std::to_string(results.found.size() + results.missing.size());
  suite.attributes = {{"name", results.scenario + " (sweep)"},
                      {"tests", tests},
                      {"failures", std::to_string(failures)},
                      {"errors", std::to_string(errors)}};
  JunitDocument document;
  document.attributes = {
      {"tests", tests}, {"failures", std::to_string(failures)}, {"errors", std::to_string(errors)}};
  document.suites.push_back(std::move(suite));
  // kMinimal: the bytes of this file as they were before it had the run's JUnit writer.
  document.rules = XmlRules::kMinimal;
  WriteFileAtomically(path, JunitText(document));
}

}  // namespace ukemi
