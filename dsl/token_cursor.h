#pragma once
// A position in a token list with the look-ahead the parsers need.
#include <vector>

#include "dsl/token.h"

namespace ukemi {

class TokenCursor {
 public:
  /// `tokens` must end with a kEnd token (Lexer::Tokenize guarantees it).
  explicit TokenCursor(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  const Token& Peek(size_t ahead = 0) const {
    const size_t i = pos_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  const Token& Next() {
    const Token& t = Peek();
    if (pos_ < tokens_.size() - 1) ++pos_;
    last_ = &t;
    return t;
  }
  /// The token Next() returned last (the first token if none was taken).
  const Token& previous() const { return last_ ? *last_ : tokens_.front(); }
  bool AtLineEnd() const { return Peek().AtLineEnd(); }
  bool AtEnd() const { return Peek().kind == TokenKind::kEnd; }
  /// Skips the rest of the current line and its newline.
  void SkipLine() {
    while (!AtLineEnd()) Next();
    if (Peek().kind == TokenKind::kNewline) Next();
  }
  /// Whether the rest of the current line holds a token the lexer rejected.
  bool LineHasInvalid() const {
    for (size_t i = pos_; i < tokens_.size() && !tokens_[i].AtLineEnd(); ++i)
      if (tokens_[i].kind == TokenKind::kInvalid) return true;
    return false;
  }

 private:
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  const Token* last_ = nullptr;
};

}  // namespace ukemi
