#pragma once
// Human-readable renderings of measured values and bounds shared by the console table and
// junit.xml (4 significant digits, unit appended).
#include <optional>
#include <string>

#include "expect/expectation_result.h"

namespace ukemi {

/// "12.35 m/s^2", "0.452 s", "2" (counts), "-" when nullopt.
std::string FormatQuantity(const std::optional<double>& value, const std::string& unit);

/// The measured value of `result`, as FormatQuantity.
std::string FormatMeasured(const ExpectationResult& result);

/// The bound of `result`: "< 78.45 m/s^2", "<= 1", "[0.4, 0.5] s", "-" when there is none.
std::string FormatLimit(const ExpectationResult& result);

}  // namespace ukemi
