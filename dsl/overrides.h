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

#include "dsl/ast.h"
#include "dsl/reporter.h"

namespace ukemi {

class OverrideApplier {
 public:
  static constexpr const char* kFile = "--set";

  OverrideApplier(Ast& ast, Reporter& reporter) : ast_(ast), reporter_(reporter) {}

  void Apply(const std::vector<std::pair<std::string, std::string>>& overrides);

  /// What a key names: the clause it sets and the statement holding it.
  struct Target {
    const StatementSpec* spec = nullptr;
    const ClauseSpec* clause = nullptr;  ///< nullptr: one of the `extra` properties.
    std::string property;                ///< The clause key, or the extra property.
    Statement* statement = nullptr;      ///< nullptr: a singular statement or a joint.
    std::string joint;                   ///< joint.NAME: NAME
    SourceLocation joint_where;
  };
  /// Resolves `key` as `--set` does, reporting errors at its characters (it starts at `where`).
  /// `extra`: properties a list statement also accepts here (`vary push.1.magnitude`).
  std::optional<Target> Resolve(const std::string& key, const SourceLocation& where,
                                const std::vector<std::string>& extra = {});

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
