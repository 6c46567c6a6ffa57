#pragma once
// Checks the `vary` lines (and `--vary`) once the scenario, its includes and `--set` are read:
// each key as `--set` resolves it (same messages, at the key on the line), each value as that
// clause's value (units, ranges), the forms (a range needs numbers, a step towards the end, a
// non-empty interval), the uniform lines' common sample count, and the number of runs against
// ParseOptions::max_runs. Produces the Scenario's variations.
#include <vector>

#include "dsl/ast.h"
#include "dsl/parse.h"
#include "dsl/reporter.h"
#include "dsl/variation.h"

namespace ukemi {

class VaryResolver {
 public:
  static constexpr const char* kFile = "--vary";

  VaryResolver(Ast& ast, Reporter& reporter, const ParseOptions& options)
      : ast_(ast), reporter_(reporter), options_(options) {}

  std::vector<Variation> Resolve();

 private:
  std::vector<VaryNode> CommandLineNodes();
  std::optional<Variation> ResolveOne(const VaryNode& node);
  std::optional<Value> ParseValue(const std::vector<Token>& tokens, const ValueSpec& spec,
                                  const std::string& key);
  void CheckCounts(const std::vector<Variation>& variations);

  Ast& ast_;
  Reporter& reporter_;
  const ParseOptions& options_;
};

}  // namespace ukemi
