#include "report/atomic_write.h"
#include "report/junit_document.h"
#include "report/slug.h"
#include "sweep/sweep_outputs.h"

namespace ukemi {

namespace {

/// The failed expectations of a run, one per line.
std::string FailedExpectations(const SweepRun& run) {
  std::string text;
  const nlohmann::ordered_json summary = ReadRunSummary(run);
  if (!summary.is_object() || !summary.contains("expectations")) return text;
  for (const auto& e : summary["expectations"])
    if (!e.value("passed", true))
      text += "expect " + e.value("text", std::string()) + " (line " +
              std::to_string(e.value("line", 0)) + "): measured " + e["measured"].dump() + "\n";
  return text;
}

}  // namespace

void WriteSweepJunit(const std::string& path, const SweepResults& results) {
  // The counts come first in the file: from the run records, which merge holds.
  size_t failures = 0, errors = results.missing.size();
  for (const SweepRun& run : results.found)
    if (!run.record.passed) ++(run.record.exit_code == 1 ? failures : errors);
  const std::string classname = "sweep." + Slugify(results.scenario);
  // One case per run, then one error per range of missing runs (a sweep of 10^9 runs with
  // one finished has two cases, not 10^9).
  const std::string tests = std::to_string(results.found.size() + results.missing.size());
  JunitSuite suite;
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
  size_t next_run = 0, next_missing = 0;
  const auto next = [&](JunitCase& test) {
    if (next_run < results.found.size()) {
      const SweepRun& run = results.found[next_run++];
      const RunRecord& r = run.record;
      test.attributes = {{"classname", classname},
                         {"name", "run " + std::to_string(r.index) + ": " + DescribeRunValues(r)}};
      if (!r.passed && r.exit_code == 1) {
        test.outcome = JunitOutcome{JunitOutcome::Kind::kFailure,
                                    {{"message", "expectation failed"}},
                                    FailedExpectations(run)};
      } else if (!r.passed) {
        test.outcome =
            JunitOutcome{JunitOutcome::Kind::kError,
                         {{"message", r.exit_code == 2 ? "invalid scenario" : "runtime failure"}},
                         r.messages};
      }
      return true;
    }
    if (next_missing < results.missing.size()) {
      const IndexRange& m = results.missing[next_missing++];
      const std::string name =
          m.size() == 1 ? "run " + std::to_string(m.first)
                        : "runs " + std::to_string(m.first) + " to " + std::to_string(m.last);
      const std::string what =
          m.size() == 1 ? "missing: the run has no results"
                        : "missing: these " + std::to_string(m.size()) + " runs have no results";
      test.attributes = {{"classname", classname}, {"name", name}};
      test.outcome = JunitOutcome{JunitOutcome::Kind::kError, {{"message", what}}, std::nullopt};
      return true;
    }
    return false;
  };
  WriteFileAtomically(path, [&](std::ostream& out) { WriteJunit(out, document, next); });
}

}  // namespace ukemi
