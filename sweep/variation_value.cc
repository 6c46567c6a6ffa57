#include "sweep/variation_value.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace ukemi {

namespace {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

VariationValue Generated(const Variation& v, double si) {
  VariationValue out;
  if (v.integer) {
    const long long n = std::llround(si);
    out.text = std::to_string(n);
    out.si = static_cast<double>(n);
    return out;
  }
  const std::string number = fmt::format("{:.12g}", si / v.written_to_si);
  out.text = v.written_unit.empty() ? number : number + " " + v.written_unit;
  out.si = std::strtod(number.c_str(), nullptr) * v.written_to_si;
  return out;
}

}  // namespace

double UniformSample(std::uint64_t seed, std::uint64_t i) {
  const std::uint64_t bits = SplitMix64(SplitMix64(seed) ^ (i * 0xD1B54A32D192ED03ull));
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

VariationValue VariationValueAt(const Variation& v, size_t i) {
  switch (v.form) {
    case Variation::Form::kList:
      return {v.texts[i], v.si[i]};
    case Variation::Form::kRange:
      return Generated(v, v.first + static_cast<double>(i) * v.step);
    case Variation::Form::kUniform:
      return Generated(v, v.low + UniformSample(v.seed, i) * (v.high - v.low));
  }
  return {};
}

}  // namespace ukemi
