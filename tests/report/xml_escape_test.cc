// The one XML escaper: markup characters, control bytes, text against attribute values, and the
// two rule sets (kStrict for the run's junit.xml, kMinimal for the merged sweep's).
#include "report/xml_escape.h"

#include <gtest/gtest.h>

#include <string>

namespace ukemi {
namespace {

using namespace std::string_literals;

TEST(XmlEscapeTest, EscapesMarkupAndControlCharacters) {
  EXPECT_EQ(XmlEscape("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
  EXPECT_EQ(XmlEscape("x\x01y\nz"), "x?y\nz");
  EXPECT_EQ(XmlEscape("x\ny", true), "x&#10;y");
}

TEST(XmlEscapeTest, StrictRulesForEveryControlByte) {
  // Text: LF and tab kept, CR as a reference, every other C0 byte and DEL as '?'.
  EXPECT_EQ(XmlEscape("a\tb\nc\rd\0e\x1b"
                      "f\x1f"
                      "g\x7f"
                      "h"s),
            "a\tb\nc&#13;d?e?f?g?h");
  // An attribute value: LF, tab and CR as references.
  EXPECT_EQ(XmlEscape("a\tb\nc\rd\x02", true), "a&#9;b&#10;c&#13;d?");
  EXPECT_EQ(XmlEscape("<'&'>", true), "&lt;&apos;&amp;&apos;&gt;");
  // Bytes from 0x80 (UTF-8) and plain text pass through.
  EXPECT_EQ(XmlEscape("\xc2\xb0 C, 9.81 m/s^2"), "\xc2\xb0 C, 9.81 m/s^2");
  EXPECT_EQ(XmlEscape(""), "");
}

TEST(XmlEscapeTest, MinimalRulesKeepApostropheDropControlBytes) {
  for (bool attribute : {false, true}) {
    EXPECT_EQ(XmlEscape("a<b>&\"c\"'d'", attribute, XmlRules::kMinimal),
              "a&lt;b&gt;&amp;&quot;c&quot;'d'");
    // LF and tab kept even in an attribute value; CR and the other C0 bytes dropped; DEL kept.
    EXPECT_EQ(XmlEscape("a\tb\nc\rd\0e\x1b"
                        "f\x7f"
                        "g"s,
                        attribute, XmlRules::kMinimal),
              "a\tb\ncdef\x7fg");
    EXPECT_EQ(XmlEscape("\xc2\xb0", attribute, XmlRules::kMinimal), "\xc2\xb0");
  }
}

}  // namespace
}  // namespace ukemi
