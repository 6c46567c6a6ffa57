#pragma once
// The preview of thesis chapter 4 (Fig. 4.3): from the robot's state after the impact, a CoM
// trajectory that brings the linear momentum to zero within each contacting limb's capabilities,
// for the adaptive-gain QP to track (strategy adaptive_mpc).
//
//   per contact c (parallel):  limb dynamics → torque-limited force polytope ∩ friction cone
//                              (Eq. 4.4–4.8, controller/polytopes)
//   all contacts (serial):     FDQP: split gravity M g and momentum M ṡ⁰ over the polytopes'
//                              vertices (Eq. 4.16–4.25, force_distribution.h)
//   per contact c (parallel):  LMPC of the virtual CoM c: from (s⁰, ṡ⁰_c) under g_c to rest
//                              (Eq. 4.26–4.30, lmpc.h), its forces F_c bounded by the polytope
//   all contacts (serial):     s̈ = (1/M) Σ_c F_c + g integrated from the real (s⁰, ṡ⁰)
//                              (Eq. 4.31) → s(t), ṡ(t), s̈(t)
//
// The model's dynamics (mass matrix, Jacobians) are read on the calling thread only; the
// parallel parts work on copies, each contact with its own QP solver, so that the plan is the
// same bit for bit with any number of threads (engine/common/thread_pool.h).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "controller/preview/force_distribution.h"
#include "controller/preview/lmpc.h"
#include "controller/qp/qp.h"

namespace ukemi {
class RobotModel;
class ThreadPool;  // engine/common/thread_pool.h
}

namespace ukemi::preview {

/// A limb in contact: its point, the joints whose torques bound its force (Eq. 4.7), the surface.
struct PreviewContact {
  std::string name;  ///< FDQP name: "lh", "rh", "lf", "rf" (Eq. 4.23's pairs), or another.
  std::string frame;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< In `frame`.
  std::vector<int> joints;                            ///< Joint indices of the limb.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< Surface normal toward the robot.
  double friction = 0.6;
};

struct PreviewSettings {
  int horizon = 15;     ///< N (§4.4).
  double step = 0.015;  ///< T [s] (§4.4).
  int threads = 4;      ///< 1: serial.
  int generators = 4;   ///< Friction-pyramid edges.
  CenterOfMassWeights weights;
  FdqpSettings fdqp;
  /// The FDQP on the polytopes' halfspaces (SolveFdqpHalfspaces: the same optimum, fewer
  /// variables) or, false, on their vertices as the thesis writes it (SolveFdqp).
  bool fdqp_halfspaces = true;
  std::string qp_backend = "goldfarb_idnani";
  /// Write every FDQP whose solve fails here (qp::DumpQpProblem, prefix "fdqp"); empty: none.
  std::string dump_dir;
};

/// One contact's part of a plan.
struct PreviewContactPlan {
  std::string name;
  bool polytope_ok = false;
  int polytope_vertices = 0, polytope_dimension = -1;
  std::string polytope_status;  ///< polytopes::ToString, or the error of the limb dynamics.
  ContactShare share;           ///< g_c, ṡ⁰_c (Eq. 4.24–4.25); zero without a polytope.
  LmpcResult lmpc;              ///< F_c over the horizon (U: N × 3).
};

struct PreviewPlan {
  bool ok = false;
  std::string failure;  ///< Why not ok ("" when ok).
  FdqpResult fdqp;
  std::vector<PreviewContactPlan> contacts;  ///< In the input's order.
  CenterOfMassTrajectory trajectory;         ///< From t = 0 at the plan's state.
  double mass = 0;
  double polytope_ms = 0, fdqp_ms = 0, lmpc_ms = 0, total_ms = 0;  ///< Wall times.
};

class Preview {
 public:
  explicit Preview(PreviewSettings settings);
  ~Preview();
  Preview(const Preview&) = delete;
  Preview& operator=(const Preview&) = delete;

  const PreviewSettings& settings() const { return settings_; }

  /// A plan at the model's current state, CoM at (com, com_velocity) (the sensors'). A contact
  /// whose polytope fails (empty, a limb dynamics error) is left out of the FDQP and LMPCs; no
  /// usable contact, a failed FDQP or a failed LMPC gives ok = false and the reason, never a
  /// throw. `t` (the controller's time) only names dumped problems.
  PreviewPlan Plan(const RobotModel& model, const std::vector<PreviewContact>& contacts,
                   const Eigen::Vector3d& com, const Eigen::Vector3d& com_velocity,
                   const Eigen::Vector3d& gravity, double t = 0);

 private:
  qp::QpSolver& ContactSolver(size_t i);

  PreviewSettings settings_;
  std::unique_ptr<ThreadPool> pool_;
  std::unique_ptr<qp::QpSolver> fdqp_solver_;
  std::vector<std::unique_ptr<qp::QpSolver>> lmpc_solvers_;  ///< One per contact slot.
};

}  // namespace ukemi::preview
