#pragma once
// One `vary` line (or `--vary`) after checking: the `--set` key it changes and how to compute
// its i-th value (docs/scenario-language.md "vary"). Values are generated on demand
// (VariationValueAt, sweep/variation_value.h), so a line of a million samples costs nothing
// until a run needs one of them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/diagnostic.h"

namespace ukemi {

struct Variation {
  enum class Form { kRange, kList, kUniform };
  /// A key that is no clause: the horizontal magnitude or direction of a push's force.
  enum class Derived { kNone, kPushMagnitude, kPushDirection };

  std::string key;      ///< As written: push.1.magnitude
  std::string set_key;  ///< The `--set` key each value becomes: push.1.force for a derived key.
  Derived derived = Derived::kNone;
  int push = 0;  ///< Derived: the push's 1-based index.
  /// Derived: the push's force (fx, fy, fz) [N] after the file and `--set`.
  std::array<double, 3> base_force_N{};
  Form form = Form::kList;
  size_t count = 0;                ///< Number of values (≥ 1).
  std::vector<std::string> texts;  ///< kList: each value as written.
  std::vector<double> si;          ///< kList: each value in SI (NaN: not a number).
  double first = 0, step = 0;      ///< kRange [SI]
  double low = 0, high = 0;        ///< kUniform: [low, high) [SI]
  std::uint64_t seed = 0;          ///< kUniform
  bool integer = false;            ///< Generated values are integers (mpc_horizon).
  std::string unit;                ///< SI unit of the values ("" for plain numbers or names).
  std::string written_unit;        ///< Unit written after the first value: generated values
  double written_to_si = 1;        ///< are printed in it ("150 ms").
  SourceLocation where;            ///< The key on the `vary` line.
};

}  // namespace ukemi
