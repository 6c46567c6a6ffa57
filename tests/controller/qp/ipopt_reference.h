#pragma once
// Reference solutions of QpProblems by Ipopt (Debian coinor-libipopt-dev 3.11, MUMPS), for the
// tests only: an interior-point NLP solver that shares no code with either backend.
#include <Eigen/Core>

#include "controller/qp/qp.h"

namespace ukemi::qp::testing {

struct IpoptReference {
  bool solved = false;  ///< Ipopt reported Solve_Succeeded (or Solved_To_Acceptable_Level).
  int status = 0;       ///< Ipopt's ApplicationReturnStatus.
  Eigen::VectorXd x;
  double objective = 0;
};

/// Solves `problem` with tight tolerances (tol 1e-12, constraint violation 1e-11, no bound
/// relaxation). The problem must be well formed (sizes).
IpoptReference SolveWithIpopt(const QpProblem& problem);

}  // namespace ukemi::qp::testing
