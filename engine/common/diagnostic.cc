#include "engine/common/diagnostic.h"

#include <algorithm>
#include <sstream>

namespace ukemi {

std::string LineOf(const std::string& text, int line) {
  if (line <= 0) return {};
  size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string::npos) return {};
    ++start;
  }
  size_t end = text.find('\n', start);
  std::string out = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  if (!out.empty() && out.back() == '\r') out.pop_back();
  return out;
}

std::string FormatDiagnostic(const Diagnostic& d) {
  std::ostringstream os;
  os << d.where.file;
  if (d.where.line > 0) {
    os << ':' << d.where.line;
    if (d.where.column > 0) os << ':' << d.where.column;
  }
  switch (d.severity) {
    case Severity::kError: os << ": error: "; break;
    case Severity::kWarning: os << ": warning: "; break;
    case Severity::kNote: os << ": note: "; break;
  }
  os << d.message << '\n';
  if (d.where.line > 0 && !d.source_line.empty()) {
    os << "  " << d.source_line << '\n';
    if (d.where.column > 0) {
      std::string caret = "  ";
      // Keep tabs so that the caret lines up under tab-indented text.
      for (int i = 0; i < d.where.column - 1 && i < static_cast<int>(d.source_line.size()); ++i)
        caret += d.source_line[static_cast<size_t>(i)] == '\t' ? '\t' : ' ';
      caret += '^';
      const int tail = std::max(0, d.where.length - 1);
      caret += std::string(static_cast<size_t>(tail), '~');
      os << caret << '\n';
    }
  }
  if (!d.hint.empty()) os << "  hint: " << d.hint << '\n';
  return os.str();
}

void DiagnosticList::Add(Diagnostic d) {
  if (d.severity == Severity::kError) ++errors_;
  items_.push_back(std::move(d));
}

void DiagnosticList::Error(SourceLocation where, std::string message, std::string hint,
                           std::string source_line) {
  Diagnostic d;
  d.where = std::move(where);
  d.message = std::move(message);
  d.hint = std::move(hint);
  d.source_line = std::move(source_line);
  Add(std::move(d));
}

std::string DiagnosticList::Format() const {
  std::string out;
  for (const auto& d : items_) out += FormatDiagnostic(d);
  return out;
}

}  // namespace ukemi
