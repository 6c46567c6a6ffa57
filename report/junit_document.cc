#include "report/junit_document.h"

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

std::string JunitText(const JunitDocument& document) {
  const XmlRules rules = document.rules;
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites";
  AppendAttributes(xml, document.attributes, rules);
  xml += ">\n";
  for (const JunitSuite& suite : document.suites) {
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
    xml += "  </testsuite>\n";
  }
  xml += "</testsuites>\n";
  return xml;
}

}  // namespace ukemi
