#pragma once
// Parses one value of a clause (a number, a quantity with its unit, a vector, a name...) from a
// token cursor, converting to SI. Used by statements, expectations and `--set` alike, so a value
// is written (and mis-written) the same way everywhere.
#include <optional>
#include <string>

#include "dsl/ast.h"
#include "dsl/grammar.h"
#include "dsl/reporter.h"
#include "dsl/token_cursor.h"

namespace ukemi {

class ValueParser {
 public:
  ValueParser(TokenCursor& cursor, Reporter& reporter) : cursor_(cursor), reporter_(reporter) {}

  /// Parses a value of `spec`; reports and returns nullopt on error.
  std::optional<Value> Parse(const ValueSpec& spec);
  /// Parses a value of `spec` that must end the line (a `--set KEY=VALUE` or a `vary` value of
  /// `key`); reports "unexpected ... after the value of 'key'" when something follows.
  std::optional<Value> ParseToLineEnd(const ValueSpec& spec, const std::string& key);
  /// Whether `t` can begin a value of `spec` (picks between `at (x, y, z) m` and `at 1 s`).
  static bool CanStart(const ValueSpec& spec, const Token& t);

  /// A number and its unit of `dims`; a plain number alone when `dims` holds Dimension::kNone.
  std::optional<Value> ParseQuantity(Dimensions dims);
  std::optional<Value> ParseName();
  std::optional<Value> ParseNameSet();

 private:
  std::optional<Value> ParseNumber(const ValueSpec& spec);
  std::optional<Value> ParseVector(const ValueSpec& spec);
  std::optional<Value> ParseChoice(const ValueSpec& spec);
  std::optional<Value> ParseString();
  std::optional<Value> ParseSwitch();
  std::optional<Value> ParseDetect();
  std::optional<Value> ParseWeight();
  std::optional<Value> ParseGains();
  std::optional<Value> ParseResolution();
  std::optional<Value> ParsePosture();
  /// The unit after a number or a vector written at `value`; its factor to SI and dimension.
  std::optional<Quantity> ParseUnit(Dimensions dims, const SourceLocation& value);
  /// Reports a unit written after a plain value (`friction 0.8 N`); true if there was one.
  bool RejectUnit(std::string_view what);
  bool ExpectNumber(const char* what, double& out);
  /// Reports "expected <what>, got <token>" (silently for a token the lexer rejected).
  void Expected(const Token& got, const std::string& what, std::string hint = {});
  /// From `first` to the last token taken.
  SourceLocation SpanFrom(const Token& first) const;

  TokenCursor& cursor_;
  Reporter& reporter_;
};

}  // namespace ukemi
