#include "controller/fall/whole_body_step.h"

#include <algorithm>
#include <stdexcept>

#include "controller/fall/contacts.h"
#include "controller/gains/adaptive_qp.h"
#include "controller/qp/qp_io.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {

WholeBodyStep::WholeBodyStep(const FallControllerConfig& config, const FallRobot& robot,
                             const RobotModel& model)
    : config_(config),
      robot_(robot),
      default_(LimitBands(model, false, false)),
      trunk_(LimitBands(model, true, false)),
      airborne_(LimitBands(model, false, true)) {
  solver_ = qp::MakeQpSolver(config_.qp_backend);
  if (!solver_)
    throw std::invalid_argument("FallController: unknown QP backend '" + config_.qp_backend + "'");
  collisions_ = robot_.CollisionPairs();
}

wbc::WbcSettings WholeBodyStep::LimitBands(const RobotModel& model, bool trunk,
                                           bool airborne) const {
  wbc::WbcSettings s;
  s.dt = config_.period_s;
  s.lambda_weight = config_.reshaping.weights.lambda;
  s.braking = config_.limit_braking;
  s.no_slip_relax_weight = config_.no_slip_relax_weight;
  const int nj = model.num_joints();
  s.joint_limit_interaction = Eigen::VectorXd::Constant(nj, s.limit_interaction);
  s.joint_limit_safety = Eigen::VectorXd::Constant(nj, s.limit_safety);
  if (trunk)
    for (int j : gains::SelectImpactJoints(model, {robot_.torso})) {
      s.joint_limit_interaction(j) = config_.reshaping.trunk_limit_interaction;
      s.joint_limit_safety(j) = config_.reshaping.trunk_limit_safety;
    }
  if (airborne) {
    for (const auto& arm : robot_.arm_joints)
      for (const auto& joint : arm) {
        const int j = JointIndex(model, joint);
        s.joint_limit_interaction(j) = config_.impact.airborne_limit_interaction;
        s.joint_limit_safety(j) = config_.impact.airborne_limit_safety;
      }
  }
  return s;
}

void WholeBodyStep::Solve(const SensorReadings& s, const RobotModel& model,
                          const std::vector<const tasks::Task*>& tasks, Bands bands, int tick,
                          ServoReferences& refs, ServoCommand& cmd, ControllerLog& log) {
  const std::vector<wbc::SupportContact> contacts = SupportContacts(s, model, config_.friction);
  const wbc::WholeBodyQp& wbc = bands == Bands::kTrunk      ? trunk_
                                : bands == Bands::kAirborne ? airborne_
                                                            : default_;
  wbc::WbcProblem& p = problem_;  // Kept between ticks: its storage is reused.
  wbc.Build(model, tasks, contacts, collisions_, p);
  // docs/controller.md, "Infeasible QPs": first the supports' no-sliding rows (Eq. 3.22) as a
  // cost, then also the torque rows left out (the servos saturate where the solution asks
  // more): a command that serves the tasks as far as the robot can, not the previous one.
  const int base_rows = model.joint_velocity_offset();
  bool relaxed = false;
  const qp::QpResult r = qp::SolveRelaxing(*solver_, p.qp,
                                           {base_rows, p.num_equalities - base_rows,
                                            wbc.settings().no_slip_relax_weight, p.num_torque_rows},
                                           &relaxed);

  ++log.qp_solves;
  log.qp_relaxed += relaxed;
  log.qp_solve_ms.push_back(r.solve_time_ms);
  last_solve_ms_ = r.solve_time_ms;
  if (!config_.qp_dump_dir.empty() && tick % 10 == 0)
    qp::DumpQpProblem(p.qp, config_.qp_dump_dir, "wbc", s.t);
  const bool finite = r.x.size() == p.qp.num_variables() && r.x.allFinite();
  if (!r.ok() || !finite) {
    // Keep the previous position command, at rest (never a NaN to a servo); count and log it.
    ++log.qp_failures;
    refs.qd_ref.setZero();
    cmd.q_ref = refs.q_ref;
    cmd.qd_ref = refs.qd_ref;
    last_status_ = 0;
    if (log.qp_failures <= 20)
      log.events.push_back({s.t, std::string("qp ") + qp::ToString(r.status) + " (" +
                                     solver_->name() + "): previous command kept"});
    return;
  }
  last_status_ = 1;
  const Eigen::VectorXd qdd = wbc::WholeBodyQp::JointAccelerations(model, p, r.x);
  const double dt = config_.period_s;
  // The references integrate the QP's accelerations (docs/controller.md: the controller keeps
  // its own reference state; the servos' static error, which holds the robot against gravity,
  // stays in q_ref − q).
  refs.qd_ref += qdd * dt;
  refs.q_ref += refs.qd_ref * dt;
  for (int j = 0; j < refs.q_ref.size(); ++j) {
    const double lo = model.joint_lower()(j) + 0.01, hi = model.joint_upper()(j) - 0.01;
    if (refs.q_ref(j) < lo || refs.q_ref(j) > hi) {
      refs.q_ref(j) = std::clamp(refs.q_ref(j), lo, hi);
      refs.qd_ref(j) = 0;
    }
  }
  cmd.q_ref = refs.q_ref;
  cmd.qd_ref = refs.qd_ref;
}

}  // namespace ukemi::fall
