#include "cli/command_options.h"

#include <cmath>
#include <cstdio>
#include <exception>

namespace ukemi {

std::optional<LoadOptions> MakeLoadOptions(const CommandOptions& options, std::string& error) {
  for (const std::string& set : options.sets) {
    const size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0) {
      error = "--set expects KEY=VALUE, got '" + set + "'";
      return std::nullopt;
    }
  }
  LoadOptions load;
  load.sets = options.sets;
  load.strategy = options.strategy;
  load.variations = options.variations;
  load.max_runs = options.max_runs;
  return load;
}

std::optional<double> ParseTimeArgument(const std::string& text) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit = text.substr(used);
  while (!unit.empty() && unit.front() == ' ') unit.erase(unit.begin());
  if (unit == "ms")
    value /= 1000.0;
  else if (!unit.empty() && unit != "s")
    return std::nullopt;
  if (!std::isfinite(value) || value < 0) return std::nullopt;
  return value;
}

void PrintToStderr(const std::string& text) {
  if (!text.empty()) std::fputs(text.c_str(), stderr);
}

void PrintUsageError(const std::string& message) {
  std::fprintf(stderr, "ukemi: error: %s\nRun with --help for more information.\n",
               message.c_str());
}

}  // namespace ukemi
