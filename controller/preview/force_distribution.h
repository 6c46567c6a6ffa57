#pragma once
// The force-distribution QP (FDQP, thesis §4.2, Eq. 4.9–4.25): splits the gravity force M g and
// the post-impact linear momentum M ṡ⁰ among the contacts c, each with its force polytope P_c in
// V-representation (vertices v_{c,i}: forces the surface can apply to the robot within the limb's
// torque limits and friction, Eq. 4.8, Appendix A):
//
//   variables  α^g_{c,i} ≥ 0, α^a_{c,i} ≥ 0, k ≥ 0                               (Eq. 4.20–4.22)
//   Σ_c Σ_i α^g_{c,i} v_{c,i} = −M g                                                 (Eq. 4.17)
//   Σ_c Σ_i α^a_{c,i} v_{c,i} = −k M ṡ⁰                                              (Eq. 4.18)
//   Σ_i α^g_{c,i} + α^a_{c,i} ≤ 1   for every c                                      (Eq. 4.19)
//   minimize  Σ_{(a,b) gravity pairs}  w_g ‖f^g_a − f^g_b‖²
//           + Σ_{(a,b) momentum pairs} w_a ‖f^a_a − f^a_b‖²  − w_k k                 (Eq. 4.23)
//           + ½ε Σ α² + ½ε_k k²       (regularization, ours: makes H positive definite)
//   with f^g_c = Σ_i α^g_{c,i} v_{c,i}, f^a_c = Σ_i α^a_{c,i} v_{c,i}; then per contact
//   −M g_c = f^g_c (Eq. 4.24),  −k M ṡ⁰_c = f^a_c (Eq. 4.25).
//
// Sign convention: the thesis writes f^g = M g (Eq. 4.15) but 4.17 asks Σ α^g v = −M g, i.e. the
// contacts apply the force that holds the robot against gravity; we follow 4.17 and 4.24.
//
// Consistency (Eq. 4.9): summing 4.24 over c gives −M Σ_c g_c = −M g, so Σ_c g_c = g; summing
// 4.25 gives −k M Σ_c ṡ⁰_c = −k M ṡ⁰, so Σ_c ṡ⁰_c = ṡ⁰ whenever k > 0. Both hold exactly with the
// thesis's definitions, numerically up to the solver's equality residual (divided by M, resp.
// by k M).
//
// Choices where the thesis is silent:
//   - Weights: the thesis gives none. Defaults w_g = w_a = 1e-4 [1/N²] (a 100 N imbalance costs
//     1), w_k = 1 [s] (k of 1/s costs 1). With the regularization ε = 1e-6 on every α
//     (dimensionless, ≤ 1) and ε_k = 1e-6 [s²] on k the QP is strictly convex (unique
//     solution: mirror-symmetric inputs give a mirror-symmetric split); the push on k,
//     w_k − ε_k k, stays within 1e-4 of w_k for k ≤ 100 1/s, so k still goes to the largest
//     value the polytopes allow (k is bounded by them: ‖k M ṡ⁰‖ ≤ Σ_c max_i ‖v_{c,i}‖).
//   - Pairs: by default (rf, lf) for gravity and (rh, lh) for momentum (Eq. 4.23); a pair whose
//     contacts are not both present is ignored (e.g. a fall on the feet and one hand).
//   - No momentum to absorb (‖ṡ⁰‖ < min_velocity): k is undefined (4.18 reads Σ α^a v = 0 and
//     −w_k k is unbounded). The QP is then solved in α^g only; k = 0, α^a = 0 and
//     ṡ⁰_c = ṡ⁰ / n_contacts (so that Σ_c ṡ⁰_c = ṡ⁰ still holds); momentum_split is false.
//   - k ≤ min_k at the optimum (the polytopes cannot take any momentum along ṡ⁰): 4.25 does not
//     define ṡ⁰_c; we return ṡ⁰_c = ṡ⁰ / n_contacts as well, with momentum_split false (the
//     status is still kOptimal: gravity is distributed).
//   - A failed solve (infeasible: the contacts cannot hold the robot; or any other status):
//     g_c = g / n_contacts, ṡ⁰_c = ṡ⁰ / n_contacts, α = 0, k = 0 (finite placeholders, not to be
//     used as a command), the status tells.
//   - Degenerate FDQPs (many α ≥ 0 active and dependent at the optimum: few vertices, k = 0,
//     and the wall_push scene's real ones) made the active-set backend report kInfeasible on
//     round-off; its Options::degenerate_tolerance handles them (Fdqp.Degenerate… test).
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "controller/qp/qp.h"

namespace ukemi::preview {

struct ContactPolytope {
  std::string name;           ///< e.g. "lh", "rh", "lf", "rf".
  Eigen::Matrix3Xd vertices;  ///< v_{c,i} [N], one per column (need not be minimal).
};

struct FdqpInput {
  std::vector<ContactPolytope> contacts;
  double mass = 0;                                         ///< M [kg].
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  ///< g [m/s²].
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< ṡ⁰ [m/s] (post-impact CoM).
};

struct FdqpSettings {
  double k_weight = 1;                    ///< w_k [s].
  double gravity_balance_weight = 1e-4;   ///< w_g [1/N²].
  double momentum_balance_weight = 1e-4;  ///< w_a [1/N²].
  std::vector<std::pair<std::string, std::string>> gravity_pairs = {{"rf", "lf"}};
  std::vector<std::pair<std::string, std::string>> momentum_pairs = {{"rh", "lh"}};
  double regularization = 1e-6;    ///< ε on every α.
  double k_regularization = 1e-6;  ///< ε_k on k [s²].
  double min_velocity = 1e-6;  ///< ‖ṡ⁰‖ below which there is no momentum to split [m/s].
  double min_k = 1e-3;  ///< k below which ṡ⁰_c is taken as undefined [1/s] (1/k: 1000 s).
  /// > 0: an FDQP whose gravity rows (Eq. 4.17) are infeasible (the limbs' polytopes cannot hold
  /// M g: the robot lies on other bodies too) is solved again with them as the cost
  /// w‖Σ α^g v + M g‖² of this weight [1/N²]; the contacts then carry what they can and Σ_c g_c
  /// falls short of g (gravity_relaxed). 0: the thesis's FDQP, which then fails.
  double gravity_relax_weight = 0;
};

/// One contact's share.
struct ContactShare {
  std::string name;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();         ///< g_c (Eq. 4.24) [m/s²].
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();        ///< ṡ⁰_c (Eq. 4.25) [m/s].
  Eigen::Vector3d gravity_force = Eigen::Vector3d::Zero();   ///< f^g_c = Σ α^g v = −M g_c [N].
  Eigen::Vector3d momentum_force = Eigen::Vector3d::Zero();  ///< f^a_c = Σ α^a v [N].
  Eigen::VectorXd alpha_g, alpha_a;                          ///< One per vertex.
};

struct FdqpResult {
  qp::QpStatus status = qp::QpStatus::kNumericalError;
  double k = 0;                 ///< [1/s].
  bool momentum_split = false;  ///< ṡ⁰_c from Eq. 4.25 (else ṡ⁰ / n_contacts, see above).
  bool gravity_relaxed = false;        ///< Solved with Eq. 4.17 as a cost (gravity_relax_weight).
  std::vector<ContactShare> contacts;  ///< In the input's order.
  double objective = 0;
  int iterations = 0;
  double solve_time_ms = 0;
  bool ok() const { return status == qp::QpStatus::kOptimal; }
};

/// The layout of the FDQP's decision vector z: α^g of all contacts (contact after contact, in the
/// input's order, vertex order inside), then α^a likewise, then k. Without momentum (‖ṡ⁰‖ <
/// min_velocity) only the α^g block.
struct FdqpLayout {
  std::vector<int> offset;  ///< First column of contact c inside a block.
  int vertices = 0;         ///< Σ_c (vertices of c): the size of a block.
  bool with_momentum = true;
  int alpha_g(int c) const { return offset[c]; }
  int alpha_a(int c) const { return vertices + offset[c]; }
  int k() const { return 2 * vertices; }
  int size() const { return with_momentum ? 2 * vertices + 1 : vertices; }
};

/// The QP of Eq. 4.17–4.23. Sets *valid false (empty problem) for inconsistent input: no
/// contact, a contact without vertices, non-finite data, M ≤ 0, negative weights.
qp::QpProblem BuildFdqp(const FdqpInput& input, const FdqpSettings& settings,
                        FdqpLayout* layout = nullptr, bool* valid = nullptr);

/// Builds and solves the FDQP and reads the split (Eq. 4.24–4.25). Never throws; invalid input →
/// kInvalidProblem without calling the solver.
FdqpResult SolveFdqp(const FdqpInput& input, const FdqpSettings& settings, qp::QpSolver& solver);

// ---------------------------------------------------------------------------------------------
// The same QP on the polytopes' H-representations (Eq. 4.8), without their vertices.
//
// Eq. 4.19 with α^g_{c,i}, α^a_{c,i} ≥ 0 says f^g_c = β^g_c p^g, f^a_c = β^a_c p^a with p^g, p^a in
// P_c and β^g_c + β^a_c ≤ 1 (β^g_c = Σ_i α^g_{c,i}): for a bounded P_c = {f : G_c f ≤ h_c} that is
// exactly  G_c f^g_c ≤ β^g_c h_c,  G_c f^a_c ≤ β^a_c h_c,  β^g_c + β^a_c ≤ 1,  β ≥ 0  (the
// perspective of P_c; β = 0 forces f = 0). Eq. 4.17, 4.18 and the cost of Eq. 4.23 are linear and
// quadratic in f^g_c, f^a_c and k alone. So the decision vector shrinks from 2 Σ_c |V_c| + 1 to
// 8 n_c + 1 variables (33 for four contacts, against 60–250 with 15–60 vertices each), the
// rows growing to 2 Σ_c |facets_c|: the same optimum in f, k, much faster for the active-set
// backend (docs/benchmarks.md). The regularization is on β (ε) and on f (ε / F², F the largest
// |h_c|, so that it weighs as ε on α would); only it differs from the vertex form, so the two
// agree on k and the forces up to it (Fdqp.HalfspaceFormMatchesTheVertexForm).

/// A contact's polytope as halfspaces {f : G f ≤ h}, bounded (Eq. 4.8).
struct ContactHalfspaces {
  std::string name;
  Eigen::Matrix<double, Eigen::Dynamic, 3> G;
  Eigen::VectorXd h;
};

struct FdqpHalfspaceInput {
  std::vector<ContactHalfspaces> contacts;
  double mass = 0;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/// Variables: per contact c (in order) f^g_c [3], f^a_c [3], β^g_c, β^a_c, then k; without
/// momentum (‖ṡ⁰‖ < min_velocity) f^g_c, β^g_c only. *valid false for inconsistent input.
qp::QpProblem BuildFdqpHalfspaces(const FdqpHalfspaceInput& input, const FdqpSettings& settings,
                                  bool* valid = nullptr);

/// Builds, solves and reads the split; ContactShare::alpha_g, alpha_a are empty (no vertices).
/// The same edge cases and placeholders as SolveFdqp. Never throws.
FdqpResult SolveFdqpHalfspaces(const FdqpHalfspaceInput& input, const FdqpSettings& settings,
                               qp::QpSolver& solver);

/// The split from a solution z of BuildFdqp's problem (used by SolveFdqp; exposed to read a
/// reference solver's z the same way).
FdqpResult ReadFdqpSolution(const FdqpInput& input, const FdqpSettings& settings,
                            const FdqpLayout& layout, const Eigen::VectorXd& z);

}  // namespace ukemi::preview
