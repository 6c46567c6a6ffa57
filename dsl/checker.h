#pragma once
// Semantic checks on the syntax tree, after includes and `--set`: value ranges, required
// clauses, the timeline against the simulation's end, duplicate surface names, the strategy,
// the expectations against what the strategy provides, and that there is a robot.
#include <string>

#include "dsl/ast.h"
#include "dsl/reporter.h"

namespace ukemi {

class Checker {
 public:
  Checker(const Ast& ast, Reporter& reporter) : ast_(ast), reporter_(reporter) {}

  /// `cross_checks`: also the checks that would only repeat an earlier syntax error's damage
  /// (a missing robot, or a statement cut short).
  void Check(bool cross_checks);
  /// Reports `v` if it is outside `range` ("WHAT must be positive, got '...'"); also for the
  /// values of `vary` lines.
  void CheckRange(const Value& v, Range range, std::string_view what);

 private:
  void CheckRanges(const Statement& s);
  void CheckRequired(const Statement& s);
  void CheckTimeline();
  void CheckSurfaceNames();
  void CheckStrategy();
  void CheckExpectations();
  void CheckRobot();
  /// The simulation duration [s] the last `simulate` sets (3 s by default).
  double Duration() const;
  std::string Text(const Value& v) const { return reporter_.sources().Text(v.where); }

  const Ast& ast_;
  Reporter& reporter_;
};

}  // namespace ukemi
