#include "cli/command_options.h"

#include <cstdio>

#include "cli/search_dirs.h"

namespace ukemi {

std::optional<ParseOptions> MakeParseOptions(const CommandOptions& options, std::string& error) {
  ParseOptions parse;
  for (const std::string& set : options.sets) {
    const size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0) {
      error = "--set expects KEY=VALUE, got '" + set + "'";
      return std::nullopt;
    }
    parse.overrides.emplace_back(set.substr(0, eq), set.substr(eq + 1));
  }
  parse.strategy = options.strategy;
  parse.variations = options.variations;
  parse.max_runs = options.max_runs;
  parse.search_dirs = RobotSearchDirs();
  return parse;
}

void PrintToStderr(const std::string& text) {
  if (!text.empty()) std::fputs(text.c_str(), stderr);
}

void PrintUsageError(const std::string& message) {
  std::fprintf(stderr, "ukemi: error: %s\nRun with --help for more information.\n",
               message.c_str());
}

}  // namespace ukemi
