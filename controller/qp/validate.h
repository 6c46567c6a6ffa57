#pragma once
// Checks shared by the backends (internal to controller/qp): sizes, finiteness, lower ≤ upper,
// symmetry of H. The positive-definiteness check is each backend's (it needs a factorization).
#include <optional>

#include "controller/qp/qp.h"

namespace ukemi::qp::internal {

/// nullopt when `problem` is well formed; else kInvalidProblem (sizes, lower > upper, an
/// infinite side that can never hold, H not symmetric) or kNumericalError (NaN or an infinity in
/// H, g, A_eq, b_eq, C; NaN in a side or bound).
std::optional<QpStatus> ValidateProblem(const QpProblem& problem);

}  // namespace ukemi::qp::internal
