#include "cli/command_options.h"

#include <fmt/format.h>

#include <charconv>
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
  if (!options.timeout.empty()) {
    const std::optional<double> t = ParseTimeArgument(options.timeout);
    if (!t) {
      error = "--timeout must be a time >= 0 (\"90s\", \"500ms\"; 0: none), got '" +
              options.timeout + "'";
      return std::nullopt;
    }
    load.timeout_s = *t;
  }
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

std::string CheckWholeNumber(const std::string& flag, const std::string& text, long long min,
                             unsigned long long max) {
  const std::string bad =
      flag + " must be a whole number >= " + std::to_string(min) + ", got '" + text + "'";
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  if (first == last) return bad;
  if (*first == '-') {
    long long value = 0;
    const auto [end, ec] = std::from_chars(first, last, value);
    if (end != last || (ec != std::errc() && ec != std::errc::result_out_of_range)) return bad;
    if (ec == std::errc() && value >= min) return {};
    return flag + " must be >= " + std::to_string(min) + ", got " + text;
  }
  unsigned long long value = 0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (end != last || (ec != std::errc() && ec != std::errc::result_out_of_range)) return bad;
  if (ec == std::errc::result_out_of_range || value > max)
    return flag + " must be <= " + std::to_string(max) + ", got " + text;
  if (min > 0 && value < static_cast<unsigned long long>(min))
    return flag + " must be >= " + std::to_string(min) + ", got " + text;
  return {};
}

std::string CheckNumber(const std::string& flag, const std::string& text,
                        std::optional<double> above) {
  double value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (first == last || end != last || ec == std::errc::invalid_argument)
    return flag + " must be a number, got '" + text + "'";
  if (ec == std::errc::result_out_of_range || !std::isfinite(value))
    return flag + " must be a finite number, got '" + text + "'";
  if (above && !(value > *above)) return fmt::format("{} must be > {}, got {}", flag, *above, text);
  return {};
}

void PrintToStderr(const std::string& text) {
  // All of it: a NUL in a message must not cut off what follows.
  if (!text.empty()) std::fwrite(text.data(), 1, text.size(), stderr);
}

void PrintUsageError(const std::string& message) {
  std::fprintf(stderr, "ukemi: error: %s\nRun with --help for more information.\n",
               message.c_str());
}

}  // namespace ukemi
