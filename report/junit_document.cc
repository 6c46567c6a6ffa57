#include "report/junit_document.h"

#include <sstream>

namespace ukemi {
namespace {

void AppendAttributes(std::string& xml, const XmlAttributes& attributes, XmlRules rules) {
  for (const auto& [name, value] : attributes)
    xml += " " + name + "=\"" + XmlEscape(value, true, rules) + "\"";
}

void AppendCase(std::string& xml, const JunitCase& c, XmlRules rules) {
  xml += "    <testcase";
  AppendAttributes(xml, c.attributes, rules);
  if (!c.outcome) {
    xml += "/>\n";
    return;
  }
  const JunitOutcome& o = *c.outcome;
  const char* element = o.kind == JunitOutcome::Kind::kFailure ? "failure" : "error";
  xml += ">\n      <";
  xml += element;
  AppendAttributes(xml, o.attributes, rules);
  if (o.text) {
    xml += ">" + XmlEscape(*o.text, false, rules) + "</" + element + ">\n";
  } else {
    xml += "/>\n";
  }
  xml += "    </testcase>\n";
}

}  // namespace

void WriteJunit(std::ostream& out, const JunitDocument& document,
                const std::function<bool(JunitCase&)>& next) {
  const XmlRules rules = document.rules;
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites";
  AppendAttributes(xml, document.attributes, rules);
  xml += ">\n";
  for (size_t s = 0; s < document.suites.size(); ++s) {
    const JunitSuite& suite = document.suites[s];
    xml += "  <testsuite";
    AppendAttributes(xml, suite.attributes, rules);
    xml += ">\n";
    if (!suite.properties.empty()) {
      xml += "    <properties>\n";
      for (const auto& [name, value] : suite.properties) {
        xml += "      <property";
        AppendAttributes(xml, {{"name", name}, {"value", value}}, rules);
        xml += "/>\n";
      }
      xml += "    </properties>\n";
    }
    for (const JunitCase& c : suite.cases) AppendCase(xml, c, rules);
    if (next && s + 1 == document.suites.size()) {
      JunitCase c;
      while (next(c)) {
        AppendCase(xml, c, rules);
        out << xml;  // A case at a time: the document is never held whole.
        xml.clear();
        c = JunitCase{};
      }
    }
    xml += "  </testsuite>\n";
  }
  xml += "</testsuites>\n";
  out << xml;
}

std::string JunitText(const JunitDocument& document) {
  std::ostringstream out;
  WriteJunit(out, document, nullptr);
  return out.str();
}

}  // namespace ukemi
