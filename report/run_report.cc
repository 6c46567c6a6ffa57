#include "report/run_report.h"

#include "expect/evaluate_expectations.h"

namespace ukemi {

bool RunReport::passed() const { return complete && input_error.empty() && AllPassed(expectations); }

}  // namespace ukemi
