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
};

}  // namespace ukemi
