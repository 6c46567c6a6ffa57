// Tokens and their locations (file:line:column, 1-based, and length).
#include "dsl/lexer.h"

#include <gtest/gtest.h>

namespace ukemi {
namespace {

struct Lexed {
  std::vector<Token> tokens;
  std::string diags;
};

Lexed Lex(const std::string& text) {
  SourceSet sources;
  DiagnosticList diags;
  Lexed out;
  {
    Reporter reporter(sources, diags);
    const std::string& kept = sources.Add("f.fall", text);
    out.tokens = Lexer(kept, "f.fall", reporter).Tokenize();
  }
  out.diags = diags.Format();
  return out;
}

std::string Kinds(const std::vector<Token>& ts) {
  std::string out;
  for (const Token& t : ts) {
    switch (t.kind) {
      case TokenKind::kWord:
        out += "w(" + t.text + ")";
        break;
      case TokenKind::kNumber:
        out += "n(" + t.text + ")";
        break;
      case TokenKind::kString:
        out += "s(" + t.value + ")";
        break;
      case TokenKind::kPunct:
        out += "p(" + t.text + ")";
        break;
      case TokenKind::kNewline:
        out += "NL";
        break;
      case TokenKind::kEnd:
        out += "END";
        break;
      case TokenKind::kInvalid:
        out += "BAD";
        break;
    }
    out += ' ';
  }
  return out;
}

TEST(Lexer, StatementTokens) {
  const Lexed l = Lex("push torso at (-0.1, 0, .2) m force (2e2, 0, 0) N\n");
  EXPECT_EQ(Kinds(l.tokens),
            "w(push) w(torso) w(at) p(() n(-0.1) p(,) n(0) p(,) n(.2) p()) w(m) w(force) p(() "
            "n(2e2) p(,) n(0) p(,) n(0) p()) w(N) NL END ");
  EXPECT_EQ(l.tokens[4].number, -0.1);
  EXPECT_EQ(l.tokens[8].number, 0.2);
  EXPECT_EQ(l.tokens[13].number, 200);
  EXPECT_FALSE(l.tokens[13].integral);
  EXPECT_TRUE(l.tokens[6].integral);
  EXPECT_EQ(l.diags, "");
}

TEST(Lexer, LocationsAreOneBasedWithLength) {
  const Lexed l = Lex("# comment\n\n  simulate 3 s\nexpect imu peak < 8 g\n");
  const Token& simulate = l.tokens[0];
  EXPECT_EQ(simulate.where.file, "f.fall");
  EXPECT_EQ(simulate.where.line, 3);
  EXPECT_EQ(simulate.where.column, 3);
  EXPECT_EQ(simulate.where.length, 8);
  const Token& lt = l.tokens[7];
  EXPECT_TRUE(lt.IsPunct('<'));
  EXPECT_EQ(lt.where.line, 4);
  EXPECT_EQ(lt.where.column, 17);
}

TEST(Lexer, CompoundUnitsAreOneWord) {
  EXPECT_EQ(Kinds(Lex("9.81 m/s^2 3000 N/m 5 N*m 2 rad/s").tokens),
            "n(9.81) w(m/s^2) n(3000) w(N/m) n(5) w(N*m) n(2) w(rad/s) NL END ");
}

TEST(Lexer, NumberGluedToAUnitOrAResolution) {
  EXPECT_EQ(Kinds(Lex("5s 2ms 1e-3 1280x720 3e").tokens),
            "n(5) w(s) n(2) w(ms) n(1e-3) n(1280) w(x720) n(3) w(e) NL END ");
  const Lexed l = Lex("5s");
  EXPECT_TRUE(l.tokens[0].spaced);
  EXPECT_FALSE(l.tokens[1].spaced);
}

TEST(Lexer, PercentIsAUnitWord) {
  const Lexed l = Lex("1 % 0.5%x");
  EXPECT_EQ(Kinds(l.tokens), "n(1) w(%) n(0.5) w(%) w(x) NL END ");
  EXPECT_EQ(l.tokens[3].where.column, 8);
  EXPECT_EQ(l.tokens[3].where.length, 1);
  EXPECT_EQ(l.diags, "");
}

TEST(Lexer, StringsWithEscapes) {
  const Lexed l = Lex(R"(scenario "a \"b\" \\ c")");
  EXPECT_EQ(l.tokens[1].value, "a \"b\" \\ c");
  EXPECT_EQ(l.tokens[1].text, R"("a \"b\" \\ c")");
}

TEST(Lexer, LineContinuation) {
  const Lexed l = Lex("simulate 3 s \\  # more\n  accuracy 1e-3\nvideo");
  EXPECT_EQ(Kinds(l.tokens), "w(simulate) n(3) w(s) w(accuracy) n(1e-3) NL w(video) NL END ");
  EXPECT_EQ(l.tokens[3].where.line, 2);
  EXPECT_EQ(l.tokens[3].where.column, 3);
}

TEST(Lexer, CrLfLineEnds) { EXPECT_EQ(Kinds(Lex("a\r\nb\r\n").tokens), "w(a) NL w(b) NL END "); }

TEST(Lexer, ErrorsBecomeInvalidTokens) {
  const Lexed l = Lex("a @ \"open\nb \x01 1e999\n");
  EXPECT_EQ(Kinds(l.tokens), "w(a) BAD BAD NL w(b) BAD BAD NL END ");
  EXPECT_EQ(l.diags,
            "f.fall:1:3: error: unexpected character '@'\n  a @ \"open\n    ^\n"
            "f.fall:1:5: error: unterminated string\n  a @ \"open\n      ^~~~~\n"
            "  hint: close it with '\"' on the same line\n"
            // The control byte is echoed escaped, and the caret after it moves by its width.
            "f.fall:2:3: error: unexpected byte 0x01\n  b \\x01 1e999\n    ^~~~\n"
            "f.fall:2:5: error: number '1e999' is out of range\n  b \\x01 1e999\n"
            "         ^~~~~\n");
}

TEST(Lexer, Utf8CharacterIsOneError) {
  const Lexed l = Lex("tilt 10\xC2\xB0\n");
  EXPECT_EQ(Kinds(l.tokens), "w(tilt) n(10) BAD NL END ");
  EXPECT_EQ(l.diags,
            // Two bytes, one column: one caret.
            "f.fall:1:8: error: unexpected character '\xC2\xB0'\n  tilt 10\xC2\xB0\n         ^\n"
            "  hint: write angles with a unit word: 10 deg\n");
}

}  // namespace
}  // namespace ukemi
