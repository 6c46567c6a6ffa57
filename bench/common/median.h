#pragma once
// The median the benchmarks report (header-only, shared by bench/*): the middle value of an odd
// count, the mean of the two middle values of an even one, NaN for none.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace ukemi::bench {

inline double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace ukemi::bench
