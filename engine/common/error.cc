#include "engine/common/error.h"

#include <sstream>

namespace ukemi {

namespace {
std::string FirstMessage(const std::vector<Diagnostic>& ds) {
  return ds.empty() ? std::string("invalid input") : FormatDiagnostic(ds.front());
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(FirstMessage(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(SourceLocation where, std::string message, std::string hint,
                       std::string source_line)
    : InputError(std::vector<Diagnostic>{
          Diagnostic{Severity::kError, std::move(where), std::move(message), std::move(hint),
                     std::move(source_line)}}) {}

std::string InputError::Format() const {
  std::string out;
  for (const auto& d : diagnostics_) out += FormatDiagnostic(d);
  return out;
}

void DemandFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::ostringstream os;
  os << "internal error: " << file << ':' << line << ": (" << condition << ") " << message;
  throw std::logic_error(os.str());
}

}  // namespace ukemi
