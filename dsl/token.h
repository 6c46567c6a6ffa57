#pragma once
// A token of the scenario language and where it was written (file:line:column, 1-based).
#include <string>
#include <string_view>

#include "engine/common/diagnostic.h"

namespace ukemi {

enum class TokenKind {
  kWord,     ///< posture, R_KNEE_P, m/s^2, % (a word may hold '/', '*', '^' between letters).
  kNumber,   ///< -0.1, 3, 1e-3
  kString,   ///< "a quoted string"
  kPunct,    ///< one of ( ) , { } [ ] = < >, and `..` on a `vary` line
  kNewline,  ///< end of a statement
  kEnd,      ///< end of the text
  kInvalid,  ///< a lexical error, already reported
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;       ///< As written (a string with its quotes).
  std::string value;      ///< kString: the contents, escapes resolved.
  double number = 0;      ///< kNumber
  bool integral = false;  ///< kNumber written without '.' or exponent.
  bool spaced = true;     ///< Preceded by whitespace (or first on its line).
  SourceLocation where;

  bool IsWord(std::string_view w) const { return kind == TokenKind::kWord && text == w; }
  bool IsPunct(char c) const {
    return kind == TokenKind::kPunct && text.size() == 1 && text[0] == c;
  }
  bool AtLineEnd() const { return kind == TokenKind::kNewline || kind == TokenKind::kEnd; }
};

/// How a token is named in "got ..." messages: 'text', "end of line", "end of file".
std::string Describe(const Token& t);

}  // namespace ukemi
