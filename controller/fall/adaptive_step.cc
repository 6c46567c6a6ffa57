#include "controller/fall/adaptive_step.h"

#include <exception>

#include "controller/qp/qp_io.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {

bool AdaptiveGainStep(const gains::AdaptiveQp& adaptive, qp::QpSolver& solver,
                      const RobotModel& model, const std::vector<const tasks::Task*>& tasks,
                      const std::vector<wbc::SupportContact>& contacts,
                      const std::vector<int>& selected, const Eigen::VectorXd& q_ref, double t,
                      const std::string& dump_dir, ServoCommand& cmd, ControllerLog& log) {
  gains::AdaptiveProblem p;
  try {
    p = adaptive.Build(model, tasks, contacts, selected, q_ref, Eigen::VectorXd::Zero(q_ref.size()),
                       {}, {cmd.K, cmd.B});
  } catch (const std::exception& e) {
    ++log.qp_failures;
    log.events.push_back({t, std::string("adaptive qp not built: ") + e.what()});
    return false;
  }
  if (!dump_dir.empty()) qp::DumpQpProblem(p.qp, dump_dir, "adaptive", t);
  // The no-sliding rows (Eq. 3.22) as a cost, then no torque rows (Eq. 3.26): they ask the
  // contacts to stop within one period, which the torque limits cannot always give after an
  // impact (`contacts relax on`, docs/controller.md "Infeasible QPs").
  bool relaxed = false;
  const qp::QpResult r =
      qp::SolveRelaxing(solver, p.qp,
                        {p.no_slip_row, 2 * p.num_contacts,
                         adaptive.settings().no_slip_relax_weight, p.num_torque_rows},
                        &relaxed);
  ++log.qp_solves;
  log.qp_relaxed += relaxed;
  log.qp_solve_ms.push_back(r.solve_time_ms);
  if (!r.ok() || r.x.size() != p.qp.num_variables() || !r.x.allFinite()) {
    ++log.qp_failures;  // The previous gains stay (§3.3.2).
    if (log.qp_failures <= 20)
      log.events.push_back(
          {t, std::string("adaptive qp ") + qp::ToString(r.status) + ": previous gains kept"});
    return false;
  }
  const gains::AdaptiveGains g = gains::AdaptiveQp::Decode(model, p, r.x);
  for (size_t i = 0; i < p.selected.size(); ++i) {
    cmd.K(p.selected[i]) = g.K(static_cast<Eigen::Index>(i));
    cmd.B(p.selected[i]) = g.B(static_cast<Eigen::Index>(i));
  }
  return true;
}

}  // namespace ukemi::fall
