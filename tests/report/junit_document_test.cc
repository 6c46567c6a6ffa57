// The one JUnit writer: the exact bytes of a document (declaration, indentation, attribute
// order, self-closing elements, properties only when there are some) and its escaping rules.
#include "report/junit_document.h"

#include <gtest/gtest.h>

namespace ukemi {
namespace {

JunitDocument Example() {
  JunitDocument d;
  d.attributes = {{"name", "u"}, {"tests", "3"}};
  JunitSuite with_properties;
  with_properties.attributes = {{"name", "a <b>"}};
  with_properties.properties = {{"strategy", "it's"}};
  with_properties.cases.push_back({{{"name", "passes"}, {"line", "4"}}, std::nullopt});
  with_properties.cases.push_back(
      {{{"name", "fails"}},
       JunitOutcome{JunitOutcome::Kind::kFailure, {{"message", "x\ny"}}, "line 1\nit's\r"}});
  JunitSuite bare;
  bare.attributes = {{"name", "b"}};
  bare.cases.push_back(
      {{{"name", "missing"}},
       JunitOutcome{JunitOutcome::Kind::kError, {{"message", "none"}}, std::nullopt}});
  d.suites = {with_properties, bare};
  return d;
}

TEST(JunitDocumentTest, WritesTheExactBytes) {
  EXPECT_EQ(JunitText(Example()),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<testsuites name=\"u\" tests=\"3\">\n"
            "  <testsuite name=\"a &lt;b&gt;\">\n"
            "    <properties>\n"
            "      <property name=\"strategy\" value=\"it&apos;s\"/>\n"
            "    </properties>\n"
            "    <testcase name=\"passes\" line=\"4\"/>\n"
            "    <testcase name=\"fails\">\n"
            "      <failure message=\"x&#10;y\">line 1\nit&apos;s&#13;</failure>\n"
            "    </testcase>\n"
            "  </testsuite>\n"
            "  <testsuite name=\"b\">\n"
            "    <testcase name=\"missing\">\n"
            "      <error message=\"none\"/>\n"
            "    </testcase>\n"
            "  </testsuite>\n"
            "</testsuites>\n");
}

TEST(JunitDocumentTest, MinimalRulesApplyToAttributesAndText) {
  JunitDocument d = Example();
  d.rules = XmlRules::kMinimal;
  const std::string xml = JunitText(d);
  EXPECT_NE(xml.find("<property name=\"strategy\" value=\"it's\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure message=\"x\ny\">line 1\nit's</failure>"), std::string::npos) << xml;
}

TEST(JunitDocumentTest, NoSuites) {
  EXPECT_EQ(JunitText(JunitDocument{}),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n</testsuites>\n");
}

}  // namespace
}  // namespace ukemi
