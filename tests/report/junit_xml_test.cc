// junit.xml: well-formed (TinyXML parses it), escaped (xml_escape_test.cc), one suite per scenario,
// one case per expectation, failures with measured/limit and file:line.
#include "report/junit_xml.h"

#include <gtest/gtest.h>
#include <tinyxml.h>

#include "tests/common/report_fixtures.h"

namespace ukemi {
namespace {

int CountChildren(const TiXmlElement* parent, const char* name) {
  int n = 0;
  for (const TiXmlElement* e = parent->FirstChildElement(name); e; e = e->NextSiblingElement(name))
    ++n;
  return n;
}

TEST(JunitXmlTest, OneSuitePerScenarioOneCasePerExpectation) {
  RunReport second = testing::MakeReport();
  second.scenario = "second";
  second.expectations.pop_back();
  const std::string xml = JunitXml({testing::MakeReport(), second});
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  ASSERT_FALSE(doc.Error()) << doc.ErrorDesc() << "\n" << xml;
  const TiXmlElement* root = doc.RootElement();
  ASSERT_STREQ(root->Value(), "testsuites");
  EXPECT_STREQ(root->Attribute("tests"), "3");
  EXPECT_STREQ(root->Attribute("failures"), "1");
  ASSERT_EQ(CountChildren(root, "testsuite"), 2);
  const TiXmlElement* suite = root->FirstChildElement("testsuite");
  EXPECT_STREQ(suite->Attribute("name"), "drop <1 m> & \"friends\"");
  EXPECT_STREQ(suite->Attribute("file"), "scenes/test.fall");
  EXPECT_STREQ(suite->Attribute("tests"), "2");
  EXPECT_STREQ(suite->Attribute("failures"), "1");
  ASSERT_EQ(CountChildren(suite, "testcase"), 2);
  const TiXmlElement* ok = suite->FirstChildElement("testcase");
  EXPECT_STREQ(ok->Attribute("name"), "no joint limit hit");
  EXPECT_EQ(ok->FirstChildElement("failure"), nullptr);
  const TiXmlElement* bad = ok->NextSiblingElement("testcase");
  EXPECT_STREQ(bad->Attribute("name"), "imu peak < 8 g");
  EXPECT_STREQ(bad->Attribute("line"), "6");
  const TiXmlElement* failure = bad->FirstChildElement("failure");
  ASSERT_NE(failure, nullptr);
  const std::string message = failure->Attribute("message");
  EXPECT_NE(message.find("312.5 m/s^2"), std::string::npos) << message;
  EXPECT_NE(message.find("78.45 m/s^2"), std::string::npos) << message;
  EXPECT_NE(message.find("scenes/test.fall:6"), std::string::npos) << message;
}

TEST(JunitXmlTest, IncompleteRunAndInvalidInputAreErrors) {
  RunReport incomplete = testing::MakeReport();
  incomplete.complete = false;
  incomplete.failure = "integrator failed at t = 0.5 s";
  RunReport invalid;
  invalid.scenario = "broken";
  invalid.file = "broken.fall";
  invalid.input_error = "broken.fall:1:1: error: unknown statement 'x' <here>\n";
  const std::string xml = JunitXml({incomplete, invalid});
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  ASSERT_FALSE(doc.Error()) << doc.ErrorDesc();
  EXPECT_STREQ(doc.RootElement()->Attribute("errors"), "2");
  const TiXmlElement* suite2 =
      doc.RootElement()->FirstChildElement("testsuite")->NextSiblingElement();
  const TiXmlElement* error = suite2->FirstChildElement("testcase")->FirstChildElement("error");
  ASSERT_NE(error, nullptr);
  EXPECT_NE(std::string(error->GetText()).find("<here>"), std::string::npos);
}

}  // namespace
}  // namespace ukemi
