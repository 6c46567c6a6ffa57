#include "dsl/lexer.h"

#include <cctype>
#include <charconv>
#include <cstdio>

namespace ukemi {

namespace {
bool IsAlpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsAlnum(char c) { return IsAlpha(c) || IsDigit(c); }
bool IsPunct(char c) {
  switch (c) {
    case '(':
    case ')':
    case ',':
    case '{':
    case '}':
    case '[':
    case ']':
    case '=':
    case '<':
    case '>':
      return true;
    default:
      return false;
  }
}
}  // namespace

SourceLocation Lexer::Here(size_t start) const {
  SourceLocation where;
  where.file = file_;
  where.line = line_;
  where.column = static_cast<int>(start - line_start_) + 1;
  where.length = static_cast<int>(pos_ > start ? pos_ - start : 1);
  return where;
}

void Lexer::Emit(TokenKind kind, size_t start) {
  if (tokens_.empty() || tokens_.back().kind == TokenKind::kNewline)
    line_first_token_ = tokens_.size();
  Token t;
  t.kind = kind;
  t.text = std::string(text_.substr(start, pos_ - start));
  t.where = Here(start);
  t.spaced = spaced_;
  tokens_.push_back(std::move(t));
  spaced_ = false;
}

bool Lexer::StartsNumber() const {
  const char c = At(pos_);
  if (IsDigit(c)) return true;
  if (c == '.') return IsDigit(At(pos_ + 1));
  if (c == '-' || c == '+')
    return IsDigit(At(pos_ + 1)) || (At(pos_ + 1) == '.' && IsDigit(At(pos_ + 2)));
  return false;
}

void Lexer::LexWord() {
  const size_t start = pos_;
  while (IsAlnum(At(pos_))) ++pos_;
  // Compound units: m/s^2, N*m, rad/s.
  while ((At(pos_) == '/' || At(pos_) == '*' || At(pos_) == '^') && IsAlnum(At(pos_ + 1))) {
    ++pos_;
    while (IsAlnum(At(pos_))) ++pos_;
  }
  Emit(TokenKind::kWord, start);
}

bool Lexer::LexVaryToken() {
  size_t first = tokens_.size();
  if (first > 0 && tokens_.back().kind != TokenKind::kNewline) first = line_first_token_;
  const size_t on_line = tokens_.size() - first;
  const bool vary = vary_lines_ || (on_line >= 1 && tokens_[first].IsWord("vary"));
  if (!vary) return false;
  const size_t key_position = vary_lines_ ? 0 : 1;
  const size_t start = pos_;
  if (on_line == key_position && IsAlpha(At(pos_))) {
    while (IsAlnum(At(pos_)) || (At(pos_) == '.' && IsAlnum(At(pos_ + 1)))) ++pos_;
    Emit(TokenKind::kWord, start);
    return true;
  }
  if (At(pos_) == '.' && At(pos_ + 1) == '.') {
    pos_ += 2;
    Emit(TokenKind::kPunct, start);
    return true;
  }
  return false;
}

void Lexer::LexNumber() {
  const size_t start = pos_;
  bool integral = true;
  if (At(pos_) == '-' || At(pos_) == '+') ++pos_;
  while (IsDigit(At(pos_))) ++pos_;
  if (At(pos_) == '.' && IsDigit(At(pos_ + 1))) {
    integral = false;
    ++pos_;
    while (IsDigit(At(pos_))) ++pos_;
  }
  if (At(pos_) == 'e' || At(pos_) == 'E') {
    size_t p = pos_ + 1;
    if (At(p) == '-' || At(p) == '+') ++p;
    if (IsDigit(At(p))) {
      integral = false;
      pos_ = p;
      while (IsDigit(At(pos_))) ++pos_;
    }
  }
  std::string_view lexeme = text_.substr(start, pos_ - start);
  if (!lexeme.empty() && lexeme[0] == '+') lexeme.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(lexeme.data(), lexeme.data() + lexeme.size(), value);
  Emit(TokenKind::kNumber, start);
  Token& t = tokens_.back();
  if (ec != std::errc() || end != lexeme.data() + lexeme.size()) {
    reporter_.Error(t.where, "number '" + t.text + "' is out of range");
    t.kind = TokenKind::kInvalid;
    return;
  }
  t.number = value;
  t.integral = integral;
}

void Lexer::LexString() {
  const size_t start = pos_++;
  std::string value;
  while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n') {
    if (text_[pos_] == '\\' && pos_ + 1 < text_.size() &&
        (text_[pos_ + 1] == '"' || text_[pos_ + 1] == '\\')) {
      value += text_[pos_ + 1];
      pos_ += 2;
      continue;
    }
    value += text_[pos_++];
  }
  if (At(pos_) != '"') {
    Emit(TokenKind::kInvalid, start);
    reporter_.Error(tokens_.back().where, "unterminated string",
                    "close it with '\"' on the same line");
    return;
  }
  ++pos_;
  Emit(TokenKind::kString, start);
  tokens_.back().value = std::move(value);
}

void Lexer::LexStray() {
  // One error per character: a UTF-8 sequence (`°`, `×`) is shown whole.
  const size_t start = pos_++;
  const unsigned char first = static_cast<unsigned char>(text_[start]);
  if (first >= 0xC0)
    while (pos_ < text_.size() && (static_cast<unsigned char>(text_[pos_]) & 0xC0) == 0x80 &&
           pos_ - start < 4)
      ++pos_;
  Emit(TokenKind::kInvalid, start);
  const std::string shown(text_.substr(start, pos_ - start));
  std::string hint;
  if (shown == "\xC2\xB0") hint = "write angles with a unit word: 10 deg";
  if (shown == "\xC3\x97") hint = "write a video size as 1280x720";
  if (pos_ - start > 1 || std::isprint(first)) {
    reporter_.Error(tokens_.back().where, "unexpected character '" + shown + "'", hint);
    return;
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", first);
  reporter_.Error(tokens_.back().where, std::string("unexpected byte ") + buf);
}

bool Lexer::SkipContinuation() {
  // `\` then only blanks (or a comment) up to the newline: the statement goes on.
  size_t p = pos_ + 1;
  while (At(p) == ' ' || At(p) == '\t' || At(p) == '\r') ++p;
  if (At(p) == '#')
    while (p < text_.size() && text_[p] != '\n') ++p;
  if (p < text_.size() && text_[p] != '\n') return false;
  pos_ = p < text_.size() ? p + 1 : p;
  ++line_;
  line_start_ = pos_;
  spaced_ = true;
  return true;
}

std::vector<Token> Lexer::Tokenize() {
  tokens_.reserve(text_.size() / 4 + 2);
  while (pos_ < text_.size() && !reporter_.saturated()) {
    const char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++pos_;
      spaced_ = true;
    } else if (c == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else if (c == '\n') {
      if (!tokens_.empty() && tokens_.back().kind != TokenKind::kNewline) {
        Emit(TokenKind::kNewline, pos_);
        tokens_.back().text.clear();
      }
      ++pos_;
      ++line_;
      line_start_ = pos_;
      spaced_ = true;
    } else if (c == '\\' && SkipContinuation()) {
      continue;
    } else if ((IsAlpha(c) || c == '.') && LexVaryToken()) {
      continue;
    } else if (c == '"') {
      LexString();
    } else if (StartsNumber()) {
      LexNumber();
    } else if (IsAlpha(c)) {
      LexWord();
    } else if (c == '%') {
      ++pos_;  // The unit word `%`: `1 %`, `1%`.
      Emit(TokenKind::kWord, pos_ - 1);
    } else if (IsPunct(c)) {
      ++pos_;
      Emit(TokenKind::kPunct, pos_ - 1);
    } else {
      LexStray();
    }
  }
  if (!tokens_.empty() && tokens_.back().kind != TokenKind::kNewline) {
    Emit(TokenKind::kNewline, pos_);
    tokens_.back().text.clear();
  }
  Emit(TokenKind::kEnd, pos_);
  tokens_.back().text.clear();
  return std::move(tokens_);
}

}  // namespace ukemi
