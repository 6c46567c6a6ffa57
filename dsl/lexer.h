#pragma once
// Text → tokens. One statement per line; `#` starts a comment; a `\` at the end of a line
// continues the statement on the next one. Lexical errors (unterminated string, stray character,
// number out of range) are reported and become kInvalid tokens.
#include <string>
#include <string_view>
#include <vector>

#include "dsl/reporter.h"
#include "dsl/token.h"

namespace ukemi {

class Lexer {
 public:
  /// `file` names the text in locations; its first line is `first_line`. `text` must outlive
  /// Tokenize().
  Lexer(std::string_view text, std::string file, Reporter& reporter, int first_line = 1)
      : text_(text), file_(std::move(file)), reporter_(reporter), line_(first_line) {}

  /// All tokens; kNewline ends each non-empty line; the last token is kEnd.
  std::vector<Token> Tokenize();
  /// Lexes every line as the rest of a `vary` line (the `--vary` pseudo-file: no keyword).
  Lexer& VaryLines() {
    vary_lines_ = true;
    return *this;
  }

 private:
  char At(size_t i) const { return i < text_.size() ? text_[i] : '\0'; }
  SourceLocation Here(size_t start) const;
  void Emit(TokenKind kind, size_t start);
  void LexWord();
  /// On a `vary` line: the key (`push.1.start`) is one word, and `..` one punctuation token.
  bool LexVaryToken();
  void LexNumber();
  void LexString();
  void LexStray();
  bool SkipContinuation();
  bool StartsNumber() const;

  std::string_view text_;
  std::string file_;
  Reporter& reporter_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  size_t line_start_ = 0;
  int line_ = 1;
  bool spaced_ = true;
  bool vary_lines_ = false;
  size_t line_first_token_ = 0;  ///< Index of the first token of the current line.
};

}  // namespace ukemi
