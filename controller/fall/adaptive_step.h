#pragma once
// One control tick of the adaptive-gain QP (Eq. 3.22–3.26), shared by the fall controller and
// the post-impact hook: build, solve, and write the selected joints' K and B into the command.
#include <string>
#include <vector>

#include "controller/gains/adaptive_qp.h"
#include "controller/qp/qp.h"
#include "engine/world/control_hook.h"
#include "engine/world/recording.h"

namespace ukemi::fall {

/// Solves the adaptive QP at the model's state (q̇_ref = 0, §3.3) and, on success, sets K, B
/// of `selected` in `cmd`. A build error or a failed solve keeps the previous gains (§3.3.2)
/// and is counted and logged in `log` (qp_solves, qp_failures, events: the first 20). With a
/// non-empty `dump_dir` the problem is written there (qp::DumpQpProblem, prefix "adaptive").
/// Returns whether the gains were updated.
bool AdaptiveGainStep(const gains::AdaptiveQp& adaptive, qp::QpSolver& solver,
                      const RobotModel& model, const std::vector<const tasks::Task*>& tasks,
                      const std::vector<wbc::SupportContact>& contacts,
                      const std::vector<int>& selected, const Eigen::VectorXd& q_ref, double t,
                      const std::string& dump_dir, ServoCommand& cmd, ControllerLog& log);

}  // namespace ukemi::fall
