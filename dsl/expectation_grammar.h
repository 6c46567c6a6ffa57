#pragma once
// The forms an `expect` line can take, as patterns of words, punctuation and slots
// ("max contact force on BODY < F"). docs/scenario-language.md lists the same forms.
#include <string_view>
#include <vector>

#include "dsl/units.h"
#include "dsl/scenario.h"

namespace ukemi {

struct ExpectationPiece {
  enum class Kind {
    kWord,    ///< A literal word: peak
    kPunct,   ///< A literal punctuation: < > [ ] ,
    kLimit,   ///< A quantity of `dims` → ExpectationSpec::limit
    kLimit2,  ///< A quantity of `dims` → ExpectationSpec::limit2
    kBody,    ///< One body name → ExpectationSpec::bodies
    kBodies,  ///< {a, b} → ExpectationSpec::bodies
  };
  Kind kind = Kind::kWord;
  std::string_view text;  ///< kWord, kPunct
  Dimensions dims = 0;    ///< kLimit, kLimit2
};

struct ExpectationForm {
  ExpectationKind kind;
  std::string_view syntax;  ///< "imu peak < 8 g"
  std::vector<ExpectationPiece> pieces;
  Dimension unit = Dimension::kNone;  ///< Of limit (and limit2), for reports.
  bool needs_fall_detection = false;
};

/// Every expectation form, in documentation order.
const std::vector<ExpectationForm>& ExpectationForms();
/// Whether `word` is a literal word of some expectation form.
bool IsExpectationWord(std::string_view word);

}  // namespace ukemi
