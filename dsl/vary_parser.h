#pragma once
// Parses the rest of a `vary` line: `KEY from A to B step S`, `KEY in {v1, v2, ...}` or
// `KEY uniform A .. B samples N seed S`. It only splits the line into the key and the tokens of
// each value; VaryResolver checks the key and the values against the grammar once the whole
// scenario is read (a key may name a push written further down, or in an include).
#include <optional>

#include "dsl/reporter.h"
#include "dsl/token_cursor.h"
#include "dsl/vary_node.h"

namespace ukemi {

class VaryParser {
 public:
  static constexpr const char* kSyntax =
      "vary KEY from A to B step S | vary KEY in {v1, v2, ...} | "
      "vary KEY uniform A .. B samples N seed S";

  VaryParser(TokenCursor& cursor, Reporter& reporter) : cursor_(cursor), reporter_(reporter) {}

  /// Parses from the key to the end of the line; reports and returns nullopt on error.
  std::optional<VaryNode> Parse();

 private:
  /// Takes the tokens up to the word `stop` (or the line end when `stop` is empty) into `out`,
  /// then `stop` itself. `after` names what the value follows, for messages.
  bool Collect(std::vector<Token>& out, std::string_view stop, std::string_view after);
  bool ParseList(VaryNode& node);

  TokenCursor& cursor_;
  Reporter& reporter_;
};

}  // namespace ukemi
