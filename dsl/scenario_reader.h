#pragma once
// Reads a scenario: the main text and its includes (depth-limited, cycles reported at the
// include), then `--set` and `--strategy`, the checks and the build. ParseScenarioFile and
// ParseScenarioText (parse.h) are thin wrappers; the fuzzer uses a MemoryLoader.
#include <optional>
#include <string>
#include <vector>

#include "dsl/ast.h"
#include "dsl/parse.h"
#include "dsl/reporter.h"
#include "dsl/source_loader.h"
#include "dsl/source_set.h"

namespace ukemi {

class ScenarioReader {
 public:
  static constexpr int kMaxIncludeDepth = 16;

  ScenarioReader(const ParseOptions& options, const SourceLoader& loader, DiagnosticList& diags)
      : options_(options), loader_(loader), reporter_(sources_, diags) {}

  std::optional<Scenario> ReadFile(const std::string& path);
  std::optional<Scenario> ReadText(const std::string& text, const std::string& file);

 private:
  /// Lexes and parses `text` (named `name`), splicing its includes in place.
  void ParseInto(const std::string& name, const std::string& text, int depth);
  void Include(const Statement& s, const std::string& from, int depth);
  /// `relative` resolved against the folder of `from`, then each search folder; "" if none.
  std::string Resolve(const std::string& relative, const std::string& from,
                      std::vector<std::string>& tried) const;
  void ResolveUrdfs();
  void ApplyStrategyOption();
  std::optional<Scenario> Finish(const std::string& file);

  const ParseOptions& options_;
  const SourceLoader& loader_;
  SourceSet sources_;
  Reporter reporter_;
  Ast ast_;
  std::vector<std::string> stack_;  ///< Identities of the files being read, outermost first.
  std::vector<std::string> names_;  ///< Their names, for cycle messages.
  std::vector<Variation> variations_;  ///< The checked `vary` lines and `--vary`.
};

}  // namespace ukemi
