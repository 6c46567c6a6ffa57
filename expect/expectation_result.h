#pragma once
// The outcome of one `expect` statement on a recorded run, with the value it measured.
#include <optional>
#include <string>

#include "dsl/scenario.h"

namespace ukemi {

struct ExpectationResult {
  ExpectationKind kind = ExpectationKind::kNoJointLimitHit;
  std::string text;  ///< As written after `expect`.
  std::string file;  ///< Scenario file of the statement.
  int line = 0;      ///< 1-based line of the statement.
  bool passed = false;
  /// What was measured, in `unit` (nullopt: nothing to measure, e.g. no impact happened).
  std::optional<double> measured;
  /// The bound the measurement is compared with, in `unit` (upper bound for intervals).
  std::optional<double> limit;
  /// Lower bound, for interval expectations only (`first impact within [T1, T2]`).
  std::optional<double> limit_low;
  std::string unit;    ///< SI unit of measured/limit ("m/s^2", "s", "N", "m", "deg"; "" counts).
  std::string detail;  ///< One human-readable sentence on why it passed or failed.
  /// When the verdict was decided, for the report's link to the moment [s]: the sample of the
  /// measured extreme (IMU peak, largest |tau|/tau_max, peak contact force), the event measured
  /// (first stop hit, fall detection, first impact, rest, hand landing), the last sample for an
  /// end-of-run measure; nullopt when nothing happened. Not in summary.json.
  std::optional<double> time_s;
};

}  // namespace ukemi
