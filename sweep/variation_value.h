#pragma once
// The i-th value of a Variation: the text given to `--set` and its SI number.
#include <cstddef>
#include <string>

#include "dsl/variation.h"

namespace ukemi {

struct VariationValue {
  std::string text;  ///< As `--set` takes it: "150 ms", "(0, 1, 0) N", "stiff".
  double si = 0;     ///< In Variation::unit; NaN for a value that is no number.
};

/// Value `i` (< v.count) of `v`: a listed value as written; a range's first + i·step and a
/// uniform sample, printed with 12 significant digits in the unit written after the first
/// value (the SI number is that of the printed text, so the run and the reports agree).
VariationValue VariationValueAt(const Variation& v, size_t i);

/// Uniform sample `i` of the stream `seed`, in [0, 1): SplitMix64 of (seed, i), so any sample
/// is computed on its own (a shard needs no others) and the same on every platform.
double UniformSample(std::uint64_t seed, std::uint64_t i);

}  // namespace ukemi
