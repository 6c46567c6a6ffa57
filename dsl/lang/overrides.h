#pragma once
// `--set KEY=VALUE`: changes a property of the scenario after the whole file is read.
//   singular statements:  STATEMENT.PROPERTY          simulate.accuracy=1e-4, robot.posture=x
//   joints:               joint.NAME[.PROPERTY]       joint.R_KNEE_P=30 deg
//   lists:                STATEMENT.N|NAME.PROPERTY   push.1.start=0.6 s, box.crate.at=(1, 0) m
//   aliases:              duration, strategy
// PROPERTY is the clause's key (grammar.h); the value is written as in a scenario file. Errors
// point into the pseudo-file `--set`, whose line N is the N-th override.
#include <string>
#include <utility>
#include <vector>

#include "dsl/lang/ast.h"
#include "dsl/lang/reporter.h"

namespace ukemi {

class OverrideApplier {
 public:
  static constexpr const char* kFile = "--set";

  OverrideApplier(Ast& ast, Reporter& reporter) : ast_(ast), reporter_(reporter) {}

  void Apply(const std::vector<std::pair<std::string, std::string>>& overrides);

 private:
  struct Segment {
    std::string text;
    SourceLocation where;
  };
  void ApplyOne(int line, const std::string& key, const std::string& value);
  /// The statement to change for a list statement (`push.2`, `box.crate`); nullptr if none.
  Statement* FindTarget(const StatementSpec& spec, const Segment& selector);
  /// Parses `value` for `clause` (its text starts at column `value_column`).
  std::optional<Value> ParseValue(const ClauseSpec& clause, int line, int value_column,
                                  const std::string& value, const std::string& key);

  Ast& ast_;
  Reporter& reporter_;
};

}  // namespace ukemi
