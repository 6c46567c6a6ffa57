#pragma once
// A scenario file read and checked: syntax, units, ranges, the timeline and the `--set`
// overrides. Robot names are resolved later, by ukemi::Check and ukemi::Simulate.
#include <optional>
#include <string>
#include <vector>

#include "dsl/scenario.h"
#include "engine/common/diagnostic.h"
#include "ukemi/load_options.h"

namespace ukemi {

struct LoadedScene {
  std::string path;                     ///< As given to LoadScene (or the name for LoadSceneText).
  std::optional<Scenario> scenario;     ///< nullopt: invalid input, see `diagnostics`.
  std::vector<Diagnostic> diagnostics;  ///< Errors, warnings and notes, in reporting order.

  bool ok() const { return scenario.has_value(); }
  /// Every diagnostic as `file:line:col: error: ...`, the source line, a caret and the hint.
  std::string FormatDiagnostics() const;
};

/// Reads the scenario file at `path` and its includes. Never throws for bad input: every error
/// of the file is in the result's diagnostics.
LoadedScene LoadScene(const std::string& path, const LoadOptions& options = {});

/// The same from text in memory; `name` is the file name used in diagnostics, and includes and
/// relative robot paths resolve against its folder.
LoadedScene LoadSceneText(const std::string& text, const std::string& name,
                          const LoadOptions& options = {});

}  // namespace ukemi
