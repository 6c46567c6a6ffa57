#pragma once
// One input of the parser fuzzer and of the robustness test: a scenario text, optionally
// followed by a line `%%` and `KEY=VALUE` lines (as `--set`), or `%strategy NAME`. Parsed with
// a MemoryLoader that holds no file, so that no include or robot path reaches the file system.
#include <string>

#include "dsl/scenario_reader.h"
#include "dsl/source_loader.h"

namespace ukemi::dsl_test {

inline void RunParserOnce(const std::string& input) {
  std::string text = input;
  ParseOptions options;
  const size_t split = input.find("\n%%\n");
  if (split != std::string::npos) {
    text = input.substr(0, split + 1);
    size_t start = split + 4;
    while (start < input.size()) {
      size_t end = input.find('\n', start);
      if (end == std::string::npos) end = input.size();
      const std::string line = input.substr(start, end - start);
      if (line.rfind("%strategy ", 0) == 0) {
        options.strategy = line.substr(10);
      } else if (const size_t eq = line.find('='); eq != std::string::npos) {
        options.overrides.emplace_back(line.substr(0, eq), line.substr(eq + 1));
      }
      start = end + 1;
    }
  }
  MemoryLoader loader;
  DiagnosticList diags;
  (void)ScenarioReader(options, loader, diags).ReadText(text, "fuzz/input.fall");
  (void)diags.Format();
}

}  // namespace ukemi::dsl_test
