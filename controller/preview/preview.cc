#include "controller/preview/preview.h"

#include <chrono>
#include <exception>
#include <optional>

#include "controller/polytopes/limb_polytope.h"
#include "controller/qp/qp_io.h"
#include "engine/common/thread_pool.h"
#include "engine/model/robot_model.h"

namespace ukemi::preview {

namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Preview::Preview(PreviewSettings settings)
    : settings_(std::move(settings)),
      pool_(std::make_unique<ThreadPool>(settings_.threads)),
      fdqp_solver_(qp::MakeQpSolver(settings_.qp_backend)) {
  if (!fdqp_solver_) fdqp_solver_ = qp::MakeQpSolver(qp::QpBackends().front());
}

Preview::~Preview() = default;

qp::QpSolver& Preview::ContactSolver(size_t i) {
  while (lmpc_solvers_.size() <= i) {
    std::unique_ptr<qp::QpSolver> s = qp::MakeQpSolver(settings_.qp_backend);
    lmpc_solvers_.push_back(s ? std::move(s) : qp::MakeQpSolver(qp::QpBackends().front()));
  }
  return *lmpc_solvers_[i];
}

PreviewPlan Preview::Plan(const RobotModel& model, const std::vector<PreviewContact>& contacts,
                          const Eigen::Vector3d& com, const Eigen::Vector3d& com_velocity,
                          const Eigen::Vector3d& gravity, double t) {
  const auto start = std::chrono::steady_clock::now();
  PreviewPlan plan;
  plan.mass = model.total_mass();
  const size_t n = contacts.size();
  plan.contacts.resize(n);
  for (size_t i = 0; i < n; ++i) ContactSolver(i);  // Slots exist before the threads start.
  if (n == 0) {
    plan.failure = "no contact to plan for";
    return plan;
  }

  // Eq. 4.4–4.6 on the calling thread (the model is not shared with the workers).
  std::vector<std::optional<polytopes::LimbDynamics>> limbs(n);
  std::vector<Eigen::VectorXd> tau_hi(n);
  for (size_t i = 0; i < n; ++i) {
    plan.contacts[i].name = contacts[i].name;
    try {
      limbs[i] = polytopes::ComputeLimbDynamics(model, contacts[i].frame, contacts[i].point,
                                                contacts[i].joints);
      tau_hi[i].resize(static_cast<Eigen::Index>(contacts[i].joints.size()));
      for (size_t k = 0; k < contacts[i].joints.size(); ++k)
        tau_hi[i](static_cast<Eigen::Index>(k)) = model.joint_effort()(contacts[i].joints[k]);
    } catch (const std::exception& e) {
      plan.contacts[i].polytope_status = e.what();
    }
  }

  // Eq. 4.7–4.8 and the friction cone, one contact per task.
  std::vector<polytopes::ContactPolytope> polytope(n);
  auto t0 = std::chrono::steady_clock::now();
  pool_->Run(static_cast<int>(n), [&](int i) {
    if (!limbs[i]) return;
    polytope[i] =
        polytopes::ComputeContactPolytope(*limbs[i], -tau_hi[i], tau_hi[i], contacts[i].normal,
                                          contacts[i].friction, settings_.generators);
  });
  plan.polytope_ms = MsSince(t0);

  // Eq. 4.16–4.25 over the contacts with a polytope.
  FdqpInput input;
  input.mass = plan.mass;
  input.gravity = gravity;
  input.velocity = com_velocity;
  FdqpHalfspaceInput halfspaces;
  halfspaces.mass = plan.mass;
  halfspaces.gravity = gravity;
  halfspaces.velocity = com_velocity;
  std::vector<size_t> used;
  for (size_t i = 0; i < n; ++i) {
    PreviewContactPlan& c = plan.contacts[i];
    if (!limbs[i]) continue;
    c.polytope_status = polytopes::ToString(polytope[i].feasible.status);
    c.polytope_ok = polytope[i].ok();
    c.polytope_dimension = polytope[i].feasible.dimension;
    c.polytope_vertices = polytope[i].feasible.num_vertices();
    if (!c.polytope_ok) continue;
    input.contacts.push_back({contacts[i].name, polytope[i].feasible.vertices});
    halfspaces.contacts.push_back(
        {contacts[i].name, polytope[i].feasible.H.G, polytope[i].feasible.H.h});
    used.push_back(i);
  }
  if (used.empty()) {
    plan.failure = "no contact has a force polytope";
    plan.total_ms = MsSince(start);
    return plan;
  }
  t0 = std::chrono::steady_clock::now();
  plan.fdqp = settings_.fdqp_halfspaces
                  ? SolveFdqpHalfspaces(halfspaces, settings_.fdqp, *fdqp_solver_)
                  : SolveFdqp(input, settings_.fdqp, *fdqp_solver_);
  plan.fdqp_ms = MsSince(t0);
  if (!plan.fdqp.ok() && !settings_.dump_dir.empty())
    qp::DumpQpProblem(settings_.fdqp_halfspaces ? BuildFdqpHalfspaces(halfspaces, settings_.fdqp)
                                                : BuildFdqp(input, settings_.fdqp),
                      settings_.dump_dir, "fdqp", t);
  if (!plan.fdqp.ok()) {
    plan.failure = std::string("force distribution ") + qp::ToString(plan.fdqp.status);
    plan.total_ms = MsSince(start);
    return plan;
  }
  for (size_t u = 0; u < used.size(); ++u) plan.contacts[used[u]].share = plan.fdqp.contacts[u];

  // Eq. 4.26–4.30: one LMPC per contact from (s⁰, ṡ⁰_c) under g_c, F_c in its polytope.
  t0 = std::chrono::steady_clock::now();
  pool_->Run(static_cast<int>(used.size()), [&](int u) {
    const size_t i = used[u];
    const ContactShare& share = plan.contacts[i].share;
    Eigen::Matrix<double, 6, 1> x0;
    x0 << com, share.velocity;
    const polytopes::HRep& H = polytope[i].feasible.H;
    const Lmpc lmpc =
        MakeCenterOfMassLmpc(plan.mass, share.gravity, settings_.step, x0, settings_.horizon,
                             Eigen::MatrixXd(H.G), H.h, settings_.weights);
    plan.contacts[i].lmpc = lmpc.Solve(*lmpc_solvers_[i]);
  });
  plan.lmpc_ms = MsSince(t0);

  // Eq. 4.31 from the real CoM state.
  std::vector<Eigen::MatrixXd> forces;
  for (size_t i : used) {
    const LmpcResult& r = plan.contacts[i].lmpc;
    if (!r.ok()) {
      plan.failure = "LMPC of " + contacts[i].name + " " + qp::ToString(r.status);
      plan.total_ms = MsSince(start);
      return plan;
    }
    forces.push_back(r.U);
  }
  plan.trajectory = CenterOfMassTrajectory::Combine(plan.mass, gravity, settings_.step, com,
                                                    com_velocity, forces);
  plan.ok = !plan.trajectory.empty();
  if (!plan.ok) plan.failure = "the force plans do not combine";
  plan.total_ms = MsSince(start);
  return plan;
}

}  // namespace ukemi::preview
