#pragma once
// Tokens of one file → statements, by recursive descent: a statement is its keyword, an optional
// positional argument and clauses (`words value`), as grammar.h lays out; `expect` lines go to
// the ExpectationParser. A syntax error is reported, the statement is kept as far as it parsed
// (marked broken) and parsing resumes at the next line, so every error of a file is listed.
#include <optional>
#include <vector>

#include "dsl/ast.h"
#include "dsl/grammar.h"
#include "dsl/reporter.h"
#include "dsl/token_cursor.h"
#include "dsl/value_parser.h"

namespace ukemi {

class Parser {
 public:
  Parser(std::vector<Token> tokens, Reporter& reporter)
      : cursor_(std::move(tokens)), reporter_(reporter), values_(cursor_, reporter) {}

  std::vector<Statement> ParseFile();

  /// Parses the value of `clause` into `statement` (also used by `--set`). False on error.
  bool ParseClauseValue(const ClauseSpec& clause, const SourceLocation& key_where,
                        Statement& statement);
  TokenCursor& cursor() { return cursor_; }

 private:
  std::optional<Statement> ParseStatement();
  bool ParsePositional(const StatementSpec& spec, const Token& keyword, Statement& s);
  bool ParseClause(const StatementSpec& spec, Statement& s);
  /// The clause whose words start at the cursor (longest first; between clauses with the same
  /// words, the one whose value can start with the next token); nullptr if none.
  const ClauseSpec* MatchClause(const StatementSpec& spec, size_t& word_count) const;
  bool IsClauseStart(const StatementSpec& spec) const;
  void ReportUnknownClause(const StatementSpec& spec, const Token& t);

  TokenCursor cursor_;
  Reporter& reporter_;
  ValueParser values_;
};

}  // namespace ukemi
