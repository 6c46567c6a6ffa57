#pragma once
// A `vary` line as parsed, before its key is resolved (docs/scenario-language.md "vary"): the
// key and the tokens of each value, kept with their locations so that the values are checked
// (VaryResolver) once the whole scenario, includes and `--set` included, is known.
#include <string>
#include <vector>

#include "dsl/token.h"

namespace ukemi {

struct VaryNode {
  enum class Form {
    kRange,    ///< from A to B step S        values: {A, B, S}
    kList,     ///< in {v1, v2, ...}          values: {v1, v2, ...}
    kUniform,  ///< uniform A .. B samples N seed S   values: {A, B, N, S}
  };
  Form form = Form::kList;
  std::string key;  ///< As written: push.1.start
  SourceLocation key_where;
  SourceLocation form_where;  ///< The word `from`, `in` or `uniform`.
  std::vector<std::vector<Token>> values;
};

}  // namespace ukemi
