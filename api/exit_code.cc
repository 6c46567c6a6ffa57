#include "ukemi/exit_code.h"

namespace ukemi {
namespace {

int Rank(ExitCode code) {
  switch (code) {
    case ExitCode::kOk: return 0;
    case ExitCode::kExpectationFailed: return 1;
    case ExitCode::kRuntimeFailure: return 2;
    case ExitCode::kInvalidInput: return 3;
    case ExitCode::kInterrupted: return 4;
  }
  return 4;
}

}  // namespace

ExitCode WorseExitCode(ExitCode a, ExitCode b) { return Rank(b) > Rank(a) ? b : a; }

}  // namespace ukemi
