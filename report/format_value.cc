#include "report/format_value.h"

#include <fmt/format.h>

namespace ukemi {
namespace {

std::string Number(double v) { return fmt::format("{:.4g}", v); }

std::string WithUnit(const std::string& number, const std::string& unit) {
  return unit.empty() ? number : number + " " + unit;
}

/// How the measured value is compared with the bound, for display.
const char* Relation(ExpectationKind kind) {
  switch (kind) {
    case ExpectationKind::kImuPeakBelow:
    case ExpectationKind::kMaxContactForceBelow:
    case ExpectationKind::kKChatterBelow:
    case ExpectationKind::kQpFailuresBelow:
    case ExpectationKind::kComRiseBelow:
      return "< ";
    case ExpectationKind::kComHeightAboveAtEnd: return "> ";
    case ExpectationKind::kNoFallSingularity: return ">= ";
    case ExpectationKind::kNoJointLimitHit: return "= ";
    default: return "<= ";
  }
}

}  // namespace

std::string FormatQuantity(const std::optional<double>& value, const std::string& unit) {
  if (!value) return "-";
  return WithUnit(Number(*value), unit);
}

std::string FormatMeasured(const ExpectationResult& r) { return FormatQuantity(r.measured, r.unit); }

std::string FormatLimit(const ExpectationResult& r) {
  if (r.limit_low && r.limit)
    return WithUnit("[" + Number(*r.limit_low) + ", " + Number(*r.limit) + "]", r.unit);
  if (!r.limit) return "-";
  return Relation(r.kind) + WithUnit(Number(*r.limit), r.unit);
}

}  // namespace ukemi
