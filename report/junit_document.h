#pragma once
// The one JUnit XML writer: a document of suites of test cases, each element's attributes in
// the order given, escaped by one XmlRules. The run's junit.xml (junit_xml.h) and the merged
// sweep's junit.xml (sweep/sweep_outputs.h) are both written by it.
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "report/xml_escape.h"

namespace ukemi {

/// An element's attributes in the order written: (name, value), the value not escaped yet.
using XmlAttributes = std::vector<std::pair<std::string, std::string>>;

/// The <failure> or <error> element of a test case that did not pass.
struct JunitOutcome {
  enum class Kind { kFailure, kError };
  Kind kind = Kind::kFailure;
  XmlAttributes attributes;
  /// The element's text, not escaped yet; none: the element is self-closing.
  std::optional<std::string> text;
};

/// One <testcase>.
struct JunitCase {
  XmlAttributes attributes;
  std::optional<JunitOutcome> outcome;  ///< None: the case passed (a self-closing element).
};

/// One <testsuite>.
struct JunitSuite {
  XmlAttributes attributes;
  /// <property name= value=/> elements, in order; none: no <properties> element.
  XmlAttributes properties;
  std::vector<JunitCase> cases;
};

/// A <testsuites> document.
struct JunitDocument {
  XmlAttributes attributes;
  std::vector<JunitSuite> suites;
  XmlRules rules = XmlRules::kStrict;  ///< How every attribute value and text is escaped.
};

/// The document as XML: the declaration, then one element per line, indented by two spaces a
/// level (an outcome's text as it is, inside its element's line).
std::string JunitText(const JunitDocument& document);

/// The same text into `out`, for a document too large to hold (a merged sweep's): the last
/// suite's cases are followed by those `next` gives, a call each, until it returns false.
void WriteJunit(std::ostream& out, const JunitDocument& document,
                const std::function<bool(JunitCase&)>& next);

}  // namespace ukemi
