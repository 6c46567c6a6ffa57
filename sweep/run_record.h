#pragma once
// DIR/runs/<index>/run.json: which sweep a run belongs to, its index and varied values, and how
// it ended. Written last (atomically), after the run's own outputs: a run folder with a
// run.json whose exit code is not 130 is finished, and a resumed sweep skips it.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sweep/variation_value.h"

namespace ukemi {

struct RunRecord {
  std::string sweep_id;  ///< SweepPlan::Id
  std::string scenario;
  size_t index = 0;                ///< 0-based run index.
  size_t runs = 0;                 ///< Runs in the whole sweep.
  std::vector<std::string> keys;   ///< Varied keys, in order.
  std::vector<std::string> units;  ///< SI unit of each key's values ("" if none).
  std::vector<VariationValue> values;
  int exit_code = 0;     ///< Of the run (docs/outputs.md); 2: the run's scenario was invalid.
  bool passed = false;   ///< Complete and every expectation held.
  std::string messages;  ///< What the run printed (diagnostics of an invalid run).

  bool finished() const { return exit_code != 130; }
};

/// Writes `record` to `path` atomically (throws std::runtime_error on failure).
void WriteRunRecord(const std::string& path, const RunRecord& record);

/// Reads a run.json; nullopt with `error` set when unreadable or malformed.
std::optional<RunRecord> ReadRunRecord(const std::string& path, std::string& error);

}  // namespace ukemi
