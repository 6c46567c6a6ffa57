#include "dsl/token.h"

namespace ukemi {

std::string Describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::kNewline:
      return "end of line";
    case TokenKind::kEnd:
      return "end of file";
    default:
      return "'" + t.text + "'";
  }
}

}  // namespace ukemi
