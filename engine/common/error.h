#pragma once
// The three failure levels (STYLE.md §6): internal checks (UKEMI_DEMAND, always armed),
// exceptions for bad API arguments, and user-input errors carrying diagnostics.
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/common/diagnostic.h"

namespace ukemi {

/// Process exit codes of the `ukemi` tool (DESIGN.md §3).
enum class ExitCode : int {
  kOk = 0,
  kExpectationFailed = 1,
  kInvalidInput = 2,
  kRuntimeFailure = 3,
  kInterrupted = 130,
};

/// Bad user input (scenario, URDF, mesh): one or more diagnostics. Maps to exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  InputError(SourceLocation where, std::string message, std::string hint = {},
             std::string source_line = {});
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  /// Every diagnostic, formatted.
  std::string Format() const;

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A failure while simulating (diverging state, integrator failure). Maps to exit code 3.
class RuntimeFailure : public std::runtime_error {
 public:
  RuntimeFailure(double time_s, std::string message)
      : std::runtime_error(message), time_s_(time_s) {}
  double time_s() const { return time_s_; }

 private:
  double time_s_;
};

[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const std::string& message);

}  // namespace ukemi

/// Always-armed internal check: a broken invariant in ukemi itself, never user input.
#define UKEMI_DEMAND(cond, msg)                                       \
  do {                                                                \
    if (!(cond)) ::ukemi::DemandFailed(#cond, __FILE__, __LINE__, msg); \
  } while (false)
