#pragma once
// How ukemi::LoadScene reads a scenario: the `--set` overrides, a `--strategy` replacement and
// the folders searched for robots and includes (docs/library.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ukemi {

struct LoadOptions {
  /// `--set KEY=VALUE` overrides as written on the command line ("duration=1.5 s",
  /// "push.1.start=0.6 s"), applied in order after the whole file is read. The keys are listed
  /// in docs/scenario-language.md; errors point into the pseudo-file `--set`.
  std::vector<std::string> sets;
  /// Replaces the scenario's controller strategy, like `ukemi run --strategy S`.
  std::optional<std::string> strategy;
  /// Searched first, in order, for a robot URDF or include path that is not found relative to
  /// the scenario file.
  std::vector<std::string> robot_dirs;
  /// Then the standard folders, StandardRobotDirs() (data_dirs.h).
  bool standard_robot_dirs = true;
  /// `--vary 'KEY from A to B step S'`: more sweep dimensions after the file's `vary` lines;
  /// errors point into the pseudo-file `--vary` (line N: the N-th).
  std::vector<std::string> variations;
  /// A scenario whose `vary` lines make more runs than this is invalid (`--max-runs`).
  std::uint64_t max_runs = 1000000;
  /// The watchdog, `--timeout` [s of wall time per run]: a run still going after it ends as a
  /// runtime failure (exit code 3) that names the simulated time reached and the slowest part.
  /// < 0: DefaultTimeout(the run's duration); 0: no watchdog.
  double timeout_s = -1;
};

/// The watchdog's default for a run that simulates `duration_s`: 60 s plus 60 s per simulated
/// second. ukemi's runs take 0.1–3 s of wall time per simulated second on two cores (about 10
/// under the sanitizers), so a run 60 times slower than that after a minute's grace has stalled.
inline double DefaultTimeout(double duration_s) { return 60.0 + 60.0 * duration_s; }

}  // namespace ukemi
