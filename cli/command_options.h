#pragma once
// The flags of `ukemi run`, `check`, `compare`, `sweep` and `merge` (docs/cli.md), as parsed
// by main.cc, and the helpers the commands share.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ukemi/load_options.h"

namespace ukemi {

struct CommandOptions {
  std::vector<std::string> scenes;       ///< SCENE... (compare: exactly one).
  std::string out;                       ///< --out DIR; empty: results/<scenario>/.
  std::optional<std::string> strategy;   ///< --strategy S (run, check).
  std::vector<std::string> strategies;   ///< --strategies a,b,... (compare).
  std::vector<std::string> sets;         ///< --set KEY=VALUE, as written.
  std::string video;                     ///< --video FILE.mp4
  std::vector<std::string> snapshots;    ///< --snapshot T, as written ("0.8s").
  std::string junit;                     ///< --junit FILE (run).
  bool plots = false;                    ///< --plots (run, compare): PNG plots (docs/plots.md).
  bool report = false;                   ///< --report (run, compare, sweep, merge): report.html.
  bool quiet = false;
  bool strict = false;  ///< --strict (check): warnings are errors (exit 2).
  int jobs = 1;
  std::vector<std::string> variations;   ///< --vary 'KEY ...' (sweep, check, run).
  std::uint64_t max_runs = 1000000;      ///< --max-runs N
  bool no_timeseries = false;            ///< --no-timeseries (sweep)
  std::string shard;                     ///< --shard K/N (sweep), as written.
  std::string metric = "imu_peak_mps2";  ///< --metric NAME (sweep, merge): the map's metric.
  std::string timeout;                   ///< --timeout T, as written; empty: the default.
};

/// LoadOptions for these flags (--set, --strategy, --vary, --max-runs, --timeout; the standard
/// robot folders). Returns nullopt and sets `error` for a --set without '=' or with an empty key.
std::optional<LoadOptions> MakeLoadOptions(const CommandOptions& options, std::string& error);

/// "0.8s", "800ms", "0.8" (seconds) → seconds; nullopt if malformed or negative.
std::optional<double> ParseTimeArgument(const std::string& text);

/// The checks of the numeric flags, for CLI11's `check`: "" when `text` is good, else the
/// message, which names the flag (main.cc prints it as "ukemi: error: MESSAGE", exit 2).
/// A whole number from `min` to `max`: "--jobs must be >= 1, got 0",
/// "--jobs must be a whole number >= 1, got 'abc'", "--jobs must be <= 2147483647, got ...".
std::string CheckWholeNumber(const std::string& flag, const std::string& text, long long min,
                             unsigned long long max);
/// A finite number, above `above` when that is given: "--mass must be > 0, got -1",
/// "--v0 must be a finite number, got 'inf'".
std::string CheckNumber(const std::string& flag, const std::string& text,
                        std::optional<double> above = std::nullopt);

/// Prints `text` (already newline-terminated) to stderr, if not empty.
void PrintToStderr(const std::string& text);

/// Prints "ukemi: error: MESSAGE" to stderr.
void PrintUsageError(const std::string& message);

}  // namespace ukemi
