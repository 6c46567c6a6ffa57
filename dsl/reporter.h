#pragma once
// Collects diagnostics with their source line (from the SourceSet) and hands them to a
// DiagnosticList in source order (file, line, column; a note stays after its error) on Flush().
// Stops after kMaxErrors errors so that a garbage input cannot flood the output.
#include <string>
#include <vector>

#include "dsl/source_set.h"
#include "engine/common/diagnostic.h"

namespace ukemi {

class Reporter {
 public:
  static constexpr int kMaxErrors = 100;

  Reporter(SourceSet& sources, DiagnosticList& diags) : sources_(sources), diags_(diags) {}
  ~Reporter() { Flush(); }
  Reporter(const Reporter&) = delete;
  Reporter& operator=(const Reporter&) = delete;

  /// Moves the diagnostics gathered so far into the DiagnosticList, sorted.
  void Flush();

  void Error(const SourceLocation& where, std::string message, std::string hint = {});
  void Warning(const SourceLocation& where, std::string message, std::string hint = {});
  void Note(const SourceLocation& where, std::string message, std::string hint = {});

  /// Errors reported through this reporter.
  int errors() const { return errors_; }
  /// True once kMaxErrors errors were reported: parsing should stop.
  bool saturated() const { return errors_ >= kMaxErrors; }
  SourceSet& sources() { return sources_; }
  const SourceSet& sources() const { return sources_; }

 private:
  void Add(Severity severity, const SourceLocation& where, std::string message, std::string hint);

  SourceSet& sources_;
  DiagnosticList& diags_;
  std::vector<Diagnostic> pending_;
  int errors_ = 0;
};

}  // namespace ukemi
