// FormatDiagnostic (engine/common/diagnostic.h): what a user's file holds is shown escaped, and
// the caret stays under the character it points at (issue 27, "Diagnostics stay readable").
#include "engine/common/diagnostic.h"

#include <gtest/gtest.h>

#include <string>

namespace ukemi {
namespace {

using namespace std::string_literals;

/// An error at `column` (bytes, 1-based) of line 2 of t.fall, `length` bytes long.
std::string Format(const std::string& line, int column, int length, const std::string& message,
                   const std::string& hint = {}) {
  Diagnostic d;
  d.where = SourceLocation{"t.fall", 2, column, length};
  d.message = message;
  d.hint = hint;
  d.source_line = line;
  return FormatDiagnostic(d);
}

TEST(Printable, KeepsTextTabsNewlinesAndUtf8) {
  EXPECT_EQ(Printable("a b\tc\nd \xC2\xB0 \xE2\x89\xA5 \xF0\x9F\x98\x80"),
            "a b\tc\nd \xC2\xB0 \xE2\x89\xA5 \xF0\x9F\x98\x80");
}

TEST(Printable, EscapesControlBytesAndWhatIsNotUtf8) {
  EXPECT_EQ(Printable("a\0b"s), "a\\x00b");
  EXPECT_EQ(Printable("\x1b[31mred\x1b[0m"), "\\x1b[31mred\\x1b[0m");
  EXPECT_EQ(Printable("\r\x7f\x01"), "\\x0d\\x7f\\x01");
  // A lone continuation byte, a truncated sequence, an overlong '/', a surrogate, 0xFF.
  EXPECT_EQ(Printable("\x80 \xE2\x89 \xC0\xAF \xED\xA0\x80 \xFF"),
            "\\x80 \\xe2\\x89 \\xc0\\xaf \\xed\\xa0\\x80 \\xff");
  // A C1 control (U+009B, the 8-bit CSI) is valid UTF-8 but drives terminals: escaped.
  EXPECT_EQ(Printable("\xC2\x9B"
                      "2J"),
            "\\xc2\\x9b2J");
}

TEST(FormatDiagnostic, NulIsEscapedAndTheCaretCoversIt) {
  EXPECT_EQ(Format("ground fric\0tion 0.8"s, 12, 1, "unexpected byte 0x00"),
            "t.fall:2:12: error: unexpected byte 0x00\n"
            "  ground fric\\x00tion 0.8\n"
            "             ^~~~\n");
}

TEST(FormatDiagnostic, CaretAfterAnEscapeMovesByItsWidth) {
  EXPECT_EQ(Format("a\x1b[1m = frction 1", 9, 7, "unknown property 'frction'"),
            "t.fall:2:9: error: unknown property 'frction'\n"
            "  a\\x1b[1m = frction 1\n"
            "             ^~~~~~~\n");
}

TEST(FormatDiagnostic, CaretAfterUtf8CountsCharactersNotBytes) {
  // "10°" then the error at 'x' (byte 11, after the 2-byte degree sign).
  EXPECT_EQ(Format("tilt 10\xC2\xB0 x", 11, 1, "unexpected 'x'"),
            "t.fall:2:11: error: unexpected 'x'\n"
            "  tilt 10\xC2\xB0 x\n"
            "           ^\n");
}

TEST(FormatDiagnostic, TabsStayTabsInTheCaretLine) {
  EXPECT_EQ(Format("\tpush x", 7, 1, "m"), "t.fall:2:7: error: m\n  \tpush x\n  \t     ^\n");
}

TEST(FormatDiagnostic, MessageHintAndFileAreEscaped) {
  Diagnostic d;
  d.where = SourceLocation{"odd\x1b.fall", 0, 0, 1};
  d.message = "cannot find robot file 'a\0b'"s;
  d.hint = "looked in \x1b[2J";
  EXPECT_EQ(FormatDiagnostic(d),
            "odd\\x1b.fall: error: cannot find robot file 'a\\x00b'\n"
            "  hint: looked in \\x1b[2J\n");
}

TEST(FormatDiagnostic, PastTheEndOfTheLine) {
  // "expected ... at the end of the line": the caret right after the line, as before.
  EXPECT_EQ(Format("simulate", 9, 1, "expected a duration"),
            "t.fall:2:9: error: expected a duration\n  simulate\n          ^\n");
  EXPECT_EQ(Format("ab", 1, 4, "runs on"), "t.fall:2:1: error: runs on\n  ab\n  ^~~~\n");
}

}  // namespace
}  // namespace ukemi
