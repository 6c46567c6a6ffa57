#pragma once
// Arm reshaping targets of the pre-impact phase (thesis §2.3, Fig. 2.4–2.6, Eq. 2.3), as pure
// geometry: the controller turns them into a shoulder-to-wrist direction task and elbow posture
// targets (controller/fall). Everything is reasoned in the fall's sagittal plane, spanned by the
// landing surface's normal n and the fall direction d^f (Eq. 2.2) made orthogonal to n.
//
// - Front fall (Fig. 2.4): the shoulder angle δ is the angle between OP_h (shoulder → hand) and
//   OP_g (shoulder → the ground below it, −n); its sign is d^f·OP_h. The thesis sets its target
//   "ad hoc"; here it is a parameter (default 0.6 rad, docs/controller.md says why).
// - Back fall (Fig. 2.6, Eq. 2.3): the hands go below the buttock, into the plane through
//   P_b^offset = P_b − offset·n with normal n, on the circle of centre O and radius R = ‖OP_h‖:
//   two solutions δ⁻, δ⁺.
// - Elbows (Yoshikawa 1985): a two-link arm's manipulability w = l₁ l₂ |sin δ_e| is largest at
//   δ_e = π/2. In a back fall the thesis warns the choice "must not be too small"; we bound it
//   so that both arm links stay clear of the impact force's line (Def. 1, see ElbowFlexion).
#include <Eigen/Core>

namespace ukemi::reshaping {

/// The unit direction at angle δ from −n toward d^f (d^f's component along n removed) [rad].
/// When d^f is within 20° of n (a fall onto a wall) it turns toward `gravity`'s component
/// along the surface instead; with neither, it is −n.
Eigen::Vector3d ArmDirection(const Eigen::Vector3d& n, const Eigen::Vector3d& d_f, double delta,
                             const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81));

/// §3.2.2 "wrists ... on the chosen BIPs": `aim` (a unit direction of ArmDirection, in the fall's
/// sagittal plane) turned about the shoulder toward a target off that plane. `lateral` is the
/// sagittal plane's normal (any vector not along `aim`; only its part orthogonal to `aim` is
/// used), `shoulder_to_target` the target seen from the shoulder and `reach` the shoulder–hand
/// distance [m]. A hand of that reach along the result has the target's lateral offset y (at most
/// 0.9 reach either side) and the sagittal direction of `aim`: the result is
/// √(reach² − y²)·aim + y·l, normalized. A target in the plane leaves `aim` unchanged.
Eigen::Vector3d AimBeside(const Eigen::Vector3d& aim, const Eigen::Vector3d& shoulder_to_target,
                          const Eigen::Vector3d& lateral, double reach);

/// The signed shoulder angle δ of a shoulder-to-hand vector (Fig. 2.4): its angle from −n, with
/// the sign of d^f·OP_h.
double ShoulderAngle(const Eigen::Vector3d& n, const Eigen::Vector3d& d_f,
                     const Eigen::Vector3d& shoulder_to_hand);

/// Eq. 2.3's two solutions in the sagittal plane through O.
struct BackFallShoulder {
  bool reachable = false;  ///< False: the circle does not reach the plane (R < its height).
  double delta_plus = 0;   ///< Hands toward d^f (beyond the shoulder, away from the feet) [rad].
  double delta_minus = 0;  ///< Hands under the body, toward the feet [rad] (≤ 0).
  Eigen::Vector3d p_plus = Eigen::Vector3d::Zero(), p_minus = Eigen::Vector3d::Zero();
};

/// Solves Eq. 2.3: P_n with (P_n − P_b^offset)·n = 0 and ‖OP_n‖ = R, P_n in the plane of n and
/// d^f through O; P_b^offset = buttock − offset·n.
BackFallShoulder SolveBackFallShoulder(const Eigen::Vector3d& shoulder, double radius,
                                       const Eigen::Vector3d& buttock, const Eigen::Vector3d& n,
                                       const Eigen::Vector3d& d_f, double offset);

/// The elbow flexion |δ_e| [rad]: Yoshikawa's optimum π/2, bounded by `max_flexion` (the joint's
/// range). In a back fall the upper arm and the forearm make angles of about δ ± δ_e/2 with the
/// force line (equal links); both stay ≥ `clearance` when δ_e ≤ 2(δ − clearance), so the
/// flexion is the largest value under that bound (at least `min_flexion`, never stretched).
double ElbowFlexion(bool back_fall, double delta, double clearance, double min_flexion,
                    double max_flexion);

}  // namespace ukemi::reshaping
