#include "dsl/reporter.h"

#include <algorithm>
#include <climits>
#include <tuple>

namespace ukemi {

void Reporter::Add(Severity severity, const SourceLocation& where, std::string message,
                   std::string hint) {
  if (saturated()) return;
  Diagnostic d;
  d.severity = severity;
  d.where = where;
  d.message = std::move(message);
  d.hint = std::move(hint);
  d.source_line = sources_.Line(where.file, where.line);
  pending_.push_back(std::move(d));
  if (severity != Severity::kError) return;
  if (++errors_ == kMaxErrors) {
    Diagnostic stop;
    stop.severity = Severity::kNote;
    stop.where = SourceLocation{where.file, 0, 0, 1};
    stop.message = "too many errors (" + std::to_string(kMaxErrors) + "); stopping here";
    pending_.push_back(std::move(stop));
  }
}

void Reporter::Flush() {
  // Group each error or warning with the notes after it; sort the groups by position. Whole-
  // file diagnostics (line 0) go last in their file, the error-limit note last of all.
  struct Group {
    std::tuple<int, int, int, size_t> key;
    std::vector<Diagnostic> items;
  };
  std::vector<Group> groups;
  for (Diagnostic& d : pending_) {
    if (d.severity == Severity::kNote && !groups.empty() && d.where.line > 0) {
      groups.back().items.push_back(std::move(d));
      continue;
    }
    int order = sources_.Order(d.where.file);
    if (order < 0 || d.where.line == 0) order = order < 0 ? INT_MAX - 1 : order;
    if (d.severity == Severity::kNote) order = INT_MAX;
    const int line = d.where.line > 0 ? d.where.line : INT_MAX;
    groups.push_back({{order, line, d.where.column, groups.size()}, {}});
    groups.back().items.push_back(std::move(d));
  }
  std::stable_sort(groups.begin(), groups.end(),
                   [](const Group& a, const Group& b) { return a.key < b.key; });
  for (Group& g : groups)
    for (Diagnostic& d : g.items) diags_.Add(std::move(d));
  pending_.clear();
}

void Reporter::Error(const SourceLocation& where, std::string message, std::string hint) {
  Add(Severity::kError, where, std::move(message), std::move(hint));
}

void Reporter::Warning(const SourceLocation& where, std::string message, std::string hint) {
  Add(Severity::kWarning, where, std::move(message), std::move(hint));
}

void Reporter::Note(const SourceLocation& where, std::string message, std::string hint) {
  Add(Severity::kNote, where, std::move(message), std::move(hint));
}

}  // namespace ukemi
