#include "sweep/sweep_plan.h"

#include <fmt/format.h>

#include <cmath>
#include <map>

namespace ukemi {

namespace {

/// 12 significant digits, rounded to 1e-9 N so that cos(90 deg) prints as 0.
std::string Component(double x) {
  const double r = std::round(x * 1e9) / 1e9;
  return fmt::format("{:.12g}", r == 0 ? 0.0 : r);
}

std::uint64_t Fnv1a(const std::string& s, std::uint64_t h = 0xcbf29ce484222325ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace

SweepPlan::SweepPlan(std::vector<Variation> variations) : variations_(std::move(variations)) {
  int uniform_dimension = -1;
  for (size_t i = 0; i < variations_.size(); ++i) {
    if (variations_[i].form == Variation::Form::kUniform) {
      if (uniform_dimension >= 0) {
        dimensions_[static_cast<size_t>(uniform_dimension)].push_back(i);
        continue;
      }
      uniform_dimension = static_cast<int>(dimensions_.size());
    }
    dimensions_.push_back({i});
  }
  for (const std::vector<size_t>& d : dimensions_) runs_ *= variations_[d.front()].count;
}

std::vector<size_t> SweepPlan::Indices(size_t run) const {
  std::vector<size_t> index(variations_.size(), 0);
  for (size_t d = dimensions_.size(); d-- > 0;) {
    const size_t n = variations_[dimensions_[d].front()].count;
    for (size_t v : dimensions_[d]) index[v] = run % n;
    run /= n;
  }
  return index;
}

std::vector<VariationValue> SweepPlan::Values(size_t run) const {
  const std::vector<size_t> index = Indices(run);
  std::vector<VariationValue> values;
  for (size_t v = 0; v < variations_.size(); ++v)
    values.push_back(VariationValueAt(variations_[v], index[v]));
  return values;
}

std::vector<std::pair<std::string, std::string>> SweepPlan::Overrides(size_t run) const {
  const std::vector<VariationValue> values = Values(run);
  std::vector<std::pair<std::string, std::string>> sets;
  struct Force {
    std::array<double, 3> base{};
    double magnitude = NAN, direction = NAN;
  };
  std::map<std::string, Force> forces;  // By set key, in key order: deterministic.
  for (size_t v = 0; v < variations_.size(); ++v) {
    const Variation& var = variations_[v];
    if (var.derived == Variation::Derived::kNone) {
      sets.emplace_back(var.set_key, values[v].text);
      continue;
    }
    Force& f = forces[var.set_key];
    f.base = var.base_force_N;
    (var.derived == Variation::Derived::kPushMagnitude ? f.magnitude : f.direction) = values[v].si;
  }
  for (const auto& [key, f] : forces) {
    const double m = std::isnan(f.magnitude) ? std::hypot(f.base[0], f.base[1]) : f.magnitude;
    const double a = std::isnan(f.direction) ? std::atan2(f.base[1], f.base[0]) : f.direction;
    sets.emplace_back(key, "(" + Component(m * std::cos(a)) + ", " + Component(m * std::sin(a)) +
                               ", " + Component(f.base[2]) + ") N");
  }
  return sets;
}

std::string SweepPlan::Id(const std::string& scenario,
                          const std::vector<std::pair<std::string, std::string>>& sets,
                          const std::string& strategy) const {
  std::string text = scenario + "\n" + strategy + "\n";
  for (const auto& [k, v] : sets) text += "set " + k + "=" + v + "\n";
  for (const Variation& v : variations_) {
    text += "vary " + v.key + " " + std::to_string(v.count) + " " +
            fmt::format("{:.17g} {:.17g}", v.first, v.step) + " " +
            fmt::format("{:.17g} {:.17g} {}", v.low, v.high, v.seed) + "\n";
    for (const std::string& t : v.texts) text += " " + t;
    text += "\n";
  }
  return fmt::format("{:016x}", Fnv1a(text));
}

}  // namespace ukemi
