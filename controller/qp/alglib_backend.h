#pragma once
// Second-opinion QP backend on ALGLIB 3.19 (Debian's libalglib-dev), its dense interior-point
// solver (minqpsetalgodenseipm). Speed is secondary: it exists to cross-check the active-set
// backend on the controller's dumped problems and in the tests. No warm start.
#include "controller/qp/qp.h"

namespace ukemi::qp {

class AlglibQpSolver final : public QpSolver {
 public:
  /// `tolerance`: the IPM's stopping threshold on primal/dual infeasibility and gap.
  explicit AlglibQpSolver(double tolerance = 1e-10) : tolerance_(tolerance) {}
  QpResult Solve(const QpProblem& problem) override;
  std::string name() const override { return "alglib"; }

 private:
  double tolerance_;
};

}  // namespace ukemi::qp
