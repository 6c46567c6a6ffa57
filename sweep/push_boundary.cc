#include "sweep/push_boundary.h"

#include <cmath>
#include <limits>
#include <map>

namespace ukemi {

namespace {

/// push.N.magnitude → N (0 if the key is something else).
int PushOf(const std::string& key, const std::string& property) {
  const std::string suffix = "." + property;
  if (key.rfind("push.", 0) != 0 || key.size() <= suffix.size() + 5 ||
      key.compare(key.size() - suffix.size(), suffix.size(), suffix) != 0)
    return 0;
  const std::string n = key.substr(5, key.size() - 5 - suffix.size());
  if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos || n.size() > 6) return 0;
  return std::stoi(n);
}

}  // namespace

std::vector<PushBoundary> ComputePushBoundaries(const SweepResults& results) {
  std::vector<PushBoundary> out;
  for (size_t m = 0; m < results.keys.size(); ++m) {
    const int push = PushOf(results.keys[m], "magnitude");
    if (push == 0) continue;
    int direction_key = -1;
    for (size_t d = 0; d < results.keys.size(); ++d)
      if (PushOf(results.keys[d], "direction") == push) direction_key = static_cast<int>(d);
    struct Group {
      std::string text;
      double rad = std::numeric_limits<double>::quiet_NaN();
      std::map<double, bool> all_passed;  // magnitude → every run there passed
    };
    std::map<double, Group> groups;  // by direction [rad]
    for (const SweepRun& run : results.found) {
      const VariationValue& mag = run.record.values[m];
      if (!std::isfinite(mag.si)) continue;
      double dir = 0;
      Group g;
      if (direction_key >= 0) {
        const VariationValue& d = run.record.values[static_cast<size_t>(direction_key)];
        dir = d.si;
        g.text = d.text;
        g.rad = d.si;
      }
      auto [it, fresh] = groups.emplace(dir, g);
      auto [cell, added] = it->second.all_passed.emplace(mag.si, run.record.passed);
      if (!added) cell->second = cell->second && run.record.passed;
    }
    for (const auto& [dir, g] : groups) {
      PushBoundary b;
      b.push = push;
      b.direction = g.text;
      b.direction_rad = g.rad;
      for (const auto& [magnitude, passed] : g.all_passed) {
        if (passed) b.max_passed_N = magnitude;
        if (!passed && !b.min_failed_N) b.min_failed_N = magnitude;
      }
      out.push_back(b);
    }
  }
  return out;
}

}  // namespace ukemi
