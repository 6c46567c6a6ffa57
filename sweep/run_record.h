#pragma once
// DIR/runs/<index>/run.json: which sweep a run belongs to, its index and varied values, and how
// it ended. Written with the run's own outputs into the run's folder before that is moved into
// place (docs/outputs.md "Sweeps"): a run folder with a run.json is finished (merge counts it);
// a resumed sweep skips it when its outcome is conclusive (exit code 0, 1 or 2) and runs it
// again after a runtime failure.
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

  /// Counted by merge (every exit code but an interruption's, which has no run.json anyway).
  bool finished() const { return exit_code != 130; }
  /// The run's own verdict (passed, failed an expectation, invalid scenario): a resumed sweep
  /// keeps it. A runtime failure (3: a diverging simulation, outputs not written) or an
  /// interruption is run again.
  bool conclusive() const { return exit_code == 0 || exit_code == 1 || exit_code == 2; }
};

/// The text of run.json.
std::string RunRecordJson(const RunRecord& record);

/// Writes `record` to `path` atomically (throws std::runtime_error on failure).
void WriteRunRecord(const std::string& path, const RunRecord& record);

/// Reads a run.json; nullopt with `error` set when unreadable or malformed.
std::optional<RunRecord> ReadRunRecord(const std::string& path, std::string& error);

}  // namespace ukemi
