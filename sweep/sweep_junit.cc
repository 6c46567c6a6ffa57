#include <fmt/format.h>

#include "report/atomic_write.h"
#include "report/slug.h"
#include "sweep/sweep_outputs.h"

namespace ukemi {

namespace {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') break;
        out += c;
    }
  }
  return out;
}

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
  std::string cases;
  const std::string classname = "sweep." + Slugify(results.scenario);
  for (const SweepRun& run : results.found) {
    const RunRecord& r = run.record;
    cases += fmt::format("    <testcase classname=\"{}\" name=\"{}\"", Escape(classname),
                         Escape("run " + std::to_string(r.index) + ": " + DescribeRunValues(r)));
    if (r.passed) {
      cases += "/>\n";
      continue;
    }
    if (r.exit_code == 1) {
      ++failures;
      const std::string failed = FailedExpectations(run);
      cases += fmt::format(
          ">\n      <failure message=\"expectation failed\">{}</failure>\n    </testcase>\n",
          Escape(failed));
    } else {
      ++errors;
      cases += fmt::format(">\n      <error message=\"{}\">{}</error>\n    </testcase>\n",
                           r.exit_code == 2 ? "invalid scenario" : "runtime failure",
                           Escape(r.messages));
    }
  }
  for (size_t index : results.missing)
    cases += fmt::format(
        "    <testcase classname=\"{}\" name=\"run {}\">\n      <error message=\"missing: the "
        "run has no results\"/>\n    </testcase>\n",
        Escape(classname), index);
  const size_t tests = results.found.size() + results.missing.size();
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format("<testsuites tests=\"{}\" failures=\"{}\" errors=\"{}\">\n", tests, failures,
                     errors);
  xml += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\">\n",
                     Escape(results.scenario + " (sweep)"), tests, failures, errors);
  xml += cases + "  </testsuite>\n</testsuites>\n";
  WriteFileAtomically(path, xml);
}

}  // namespace ukemi
