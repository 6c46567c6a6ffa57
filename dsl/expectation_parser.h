#pragma once
// `expect ...` lines: matches the words after `expect` against the forms of
// expectation_grammar.h, word by word, so that a misspelt word is reported where it is, with
// the words that could come there.
#include <optional>

#include "dsl/ast.h"
#include "dsl/reporter.h"
#include "dsl/token_cursor.h"

namespace ukemi {

class ExpectationParser {
 public:
  ExpectationParser(TokenCursor& cursor, Reporter& reporter)
      : cursor_(cursor), reporter_(reporter) {}

  /// Parses the rest of the line after the `expect` keyword; nullopt after reporting an error.
  std::optional<ExpectNode> Parse(const Token& keyword);

 private:
  /// The text of the line from `first` to the last token taken.
  void SetText(const Token& first, ExpectNode& node) const;

  TokenCursor& cursor_;
  Reporter& reporter_;
};

}  // namespace ukemi
