#pragma once
// `--shard K/N`: the K-th (0-based) of N deterministic slices of a sweep's runs. Run i belongs
// to shard i mod N, so that neighbouring runs (similar cost) spread over the shards.
#include <cstddef>
#include <optional>
#include <string>

namespace ukemi {

struct Shard {
  size_t index = 0;  ///< K, 0 ≤ K < N
  size_t count = 1;  ///< N ≥ 1

  bool Holds(size_t run) const { return run % count == index; }
  /// "K/N"; nullopt when malformed, N = 0 or K ≥ N.
  static std::optional<Shard> Parse(const std::string& text);
  std::string Name() const;  ///< "K-of-N", for file names.
};

}  // namespace ukemi
