#pragma once
// The runs of a sweep: the Cartesian product of its variations, uniform lines zipped into one
// dimension (the position of the first), the last dimension varying fastest. Run i's values
// and `--set` overrides are computed from i alone, so shards need no coordination.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "sweep/variation_value.h"
#include "dsl/variation.h"

namespace ukemi {

class SweepPlan {
 public:
  explicit SweepPlan(std::vector<Variation> variations);

  size_t runs() const { return runs_; }
  const std::vector<Variation>& variations() const { return variations_; }
  /// The value of each variation in run `run`, in variation order.
  std::vector<VariationValue> Values(size_t run) const;
  /// The `--set` overrides of run `run`: one per variation, derived push keys folded into one
  /// `push.N.force` per push (magnitude and direction in the force's xy plane, z kept).
  std::vector<std::pair<std::string, std::string>> Overrides(size_t run) const;
  /// Identifies the sweep (scenario name, keys, values, the `--set` and `--strategy` options):
  /// 16 hex digits; the shards of one sweep share it, wherever the scenario file lies.
  std::string Id(const std::string& scenario,
                 const std::vector<std::pair<std::string, std::string>>& sets,
                 const std::string& strategy) const;

 private:
  std::vector<size_t> Indices(size_t run) const;

  std::vector<Variation> variations_;
  std::vector<std::vector<size_t>> dimensions_;  ///< Variations of each dimension.
  size_t runs_ = 1;
};

}  // namespace ukemi
