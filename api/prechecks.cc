#include "ukemi/prechecks.h"

#include <fmt/format.h>

#include <algorithm>

namespace ukemi {

void CheckSnapshotTimes(LoadedScene& scene, const std::vector<double>& times_s,
                        const std::vector<std::string>& written) {
  if (!scene.scenario) return;
  const double end = scene.scenario->world.sim.duration_s;
  bool invalid = false;
  for (size_t i = 0; i < times_s.size(); ++i) {
    if (times_s[i] <= end) continue;
    const std::string text = i < written.size() ? written[i] : fmt::format("{:g} s", times_s[i]);
    Diagnostic d;
    d.where = SourceLocation{"--snapshot", static_cast<int>(i) + 1, 1,
                             std::max(1, static_cast<int>(text.size()))};
    d.message = fmt::format("--snapshot {:g} s comes after the simulation of {} ends ({:g} s)",
                            times_s[i], scene.path, end);
    d.hint = fmt::format(
        "ask for a time up to {:g} s, or lengthen the simulation (--set "
        "duration={:g}s)",
        end, times_s[i]);
    d.source_line = text;
    scene.diagnostics.push_back(std::move(d));
    invalid = true;
  }
  if (invalid) scene.scenario.reset();
}

std::vector<std::string> ParseStrategyList(const std::vector<std::string>& written,
                                           std::string& error) {
  std::string all;
  for (const std::string& w : written) all += (all.empty() ? "" : ",") + w;
  std::vector<std::string> strategies;
  if (written.empty() || all.empty()) {
    error = "--strategies needs at least one strategy, got " +
            std::string(written.empty() ? "none" : "an empty list");
    return {};
  }
  for (size_t start = 0;;) {
    const size_t comma = all.find(',', start);
    strategies.push_back(all.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (size_t i = 0; i < strategies.size(); ++i) {
    const auto before = strategies.begin() + static_cast<std::ptrdiff_t>(i);
    if (strategies[i].empty()) {
      error = fmt::format("--strategies '{}': strategy {} of {} is empty", all, i + 1,
                          strategies.size());
      return {};
    }
    if (std::find(strategies.begin(), before, strategies[i]) != before) {
      error = "--strategies '" + all + "' lists '" + strategies[i] +
              "' twice: its runs would share one output folder";
      return {};
    }
  }
  error.clear();
  return strategies;
}

}  // namespace ukemi
