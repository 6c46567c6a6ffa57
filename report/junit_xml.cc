#include "report/junit_xml.h"

#include <fmt/format.h>

#include "report/atomic_write.h"
#include "report/format_value.h"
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

std::string Attr(const char* name, const std::string& value) {
  return fmt::format(" {}=\"{}\"", name, XmlEscape(value, true));
}

void AppendSuite(std::string& xml, const RunReport& r) {
  const SuiteCounts c = Count(r);
  const std::string classname = "ukemi." + Slugify(r.scenario);
  xml += "  <testsuite" + Attr("name", r.scenario) + Attr("file", r.file) +
         fmt::format(" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\" time=\"{:.3f}\">\n",
                     c.tests, c.failures, c.errors, r.wall_time_s);
  xml += "    <properties>\n      <property name=\"strategy\"" + Attr("value", r.strategy) +
         "/>\n    </properties>\n";
  if (!r.input_error.empty()) {
    xml += "    <testcase name=\"scenario is valid\"" + Attr("classname", classname) +
           Attr("file", r.file) + ">\n      <error type=\"invalid input\"" +
           Attr("message", "invalid scenario: " + r.file) + ">" + XmlEscape(r.input_error) +
           "</error>\n    </testcase>\n";
  }
  for (const ExpectationResult& e : r.expectations) {
    xml += "    <testcase" + Attr("name", e.text) + Attr("classname", classname) +
           Attr("file", e.file) + fmt::format(" line=\"{}\"", e.line);
    if (e.passed) {
      xml += "/>\n";
      continue;
    }
    const std::string message = fmt::format("measured {}, limit {} ({}:{})", FormatMeasured(e),
                                            FormatLimit(e), e.file, e.line);
    xml += ">\n      <failure type=\"expectation\"" + Attr("message", message) + ">" +
           XmlEscape(fmt::format("{}:{}: expect {}: {}", e.file, e.line, e.text, e.detail)) +
           "</failure>\n    </testcase>\n";
  }
  if (r.input_error.empty() && !r.complete) {
    xml += "    <testcase name=\"simulation completes\"" + Attr("classname", classname) +
           Attr("file", r.file) + ">\n      <error type=\"runtime failure\"" +
           Attr("message", r.failure.empty() ? "incomplete run" : r.failure) +
           fmt::format(">stopped at t = {:.4g} s</error>\n    </testcase>\n", r.sim_time_s);
  }
  xml += "  </testsuite>\n";
}

}  // namespace

std::string XmlEscape(const std::string& text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\n': out += attribute ? "&#10;" : "\n"; break;
      case '\r': out += "&#13;"; break;
      case '\t': out += attribute ? "&#9;" : "\t"; break;
      default: out += (c < 0x20 || c == 0x7f) ? '?' : ch;
    }
  }
  return out;
}

std::string JunitXml(const std::vector<RunReport>& reports) {
  SuiteCounts total;
  double time = 0;
  for (const RunReport& r : reports) {
    const SuiteCounts c = Count(r);
    total.tests += c.tests;
    total.failures += c.failures;
    total.errors += c.errors;
    time += r.wall_time_s;
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += fmt::format(
      "<testsuites name=\"ukemi\" tests=\"{}\" failures=\"{}\" errors=\"{}\" time=\"{:.3f}\">\n",
      total.tests, total.failures, total.errors, time);
  for (const RunReport& r : reports) AppendSuite(xml, r);
  xml += "</testsuites>\n";
  return xml;
}

void WriteJunitXml(const std::string& path, const std::vector<RunReport>& reports) {
  WriteFileAtomically(path, JunitXml(reports));
}

}  // namespace ukemi
