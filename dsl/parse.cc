#include "dsl/parse.h"

#include "dsl/scenario_reader.h"
#include "dsl/source_loader.h"

namespace ukemi {

std::optional<Scenario> ParseScenarioFile(const std::string& path, const ParseOptions& options,
                                          DiagnosticList& diags) {
  FileSystemLoader loader;
  return ScenarioReader(options, loader, diags).ReadFile(path);
}

std::optional<Scenario> ParseScenarioText(const std::string& text, const std::string& file,
                                          const ParseOptions& options, DiagnosticList& diags) {
  FileSystemLoader loader;
  return ScenarioReader(options, loader, diags).ReadText(text, file);
}

}  // namespace ukemi
