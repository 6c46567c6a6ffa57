#pragma once
// Fall-singularity measures (thesis §2.2, "Taxonomy of fall singularities").
//
// Def. 1: "For all joints, a fall singularity exists if the line passing through the impacting
// body joint and its parent joint is aligned with the impact force direction."
// Eq. 2.1: with several contacts (closed kinematic loop), a singularity happens when
// (Σ_i J_iᵀ F_i^ext) · S_M = 0: the impact forces produce no torque on motor M (it cannot comply).
// §2.2 then asks for a minimal angle to the singularity, 10° (≈ 17 % of the motor's force,
// sin 10° = 0.174), so both measures are returned as angles in degrees, 0 = singular.
#include <Eigen/Core>
#include <vector>

namespace ukemi::singularity {

/// §2.2's minimal angle to a fall singularity [deg].
inline constexpr double kMinSingularityAngleDeg = 10.0;

/// Def. 1 as a measure, for one impacting limb.
struct LimbSingularity {
  bool valid = false;       ///< False: zero force direction, non-finite input, or no usable line.
  double angle_deg = 90.0;  ///< min over the lines below, in [0°, 90°]; 0 = aligned = singular.
  int argmin = -1;  ///< Which line: 0 = contact → first joint, k = (k−1)-th → k-th kept.
  /// Angle of each line, in order: contact → first kept joint, then kept joint → next kept one.
  std::vector<double> line_angles_deg;
  /// Indices into `joint_origins` of the joints kept (the first of each group within the
  /// coincidence tolerance of the previous kept point).
  std::vector<int> kept_joints;
};

/// Def. 1 measure. Computes, for the polyline contact → joint_origins[0] → joint_origins[1] → …
/// (world positions of the joint origins from the impacting body toward the root, nearest
/// first), the angle between each segment's line and the expected impact force line (through
/// the contact, along `force_direction`: the surface normal, or a friction-cone direction;
/// its sign does not matter, lines are unoriented): acos(|û·f̂|) ∈ [0°, 90°]. A joint origin
/// within `coincide_tolerance` (default 1 cm) of the previous kept point (the contact, or the
/// previous kept joint) is skipped: several joints at one origin (a 3-DoF shoulder) have no
/// line between them and the next distinct origin defines the line for all of them. The
/// limb's angle is the minimum: the line closest to the force line. Why the minimum: Def. 1
/// says "for all joints"; the limb is as singular as its worst joint. The contact → first joint
/// line is included: it is the impacting body's own line to its joint (Fig. 2.1, the wrist or
/// the knee). Only line directions are compared, not whether the lines pass through the
/// contact: a parallel line offset from the force line is still "aligned" in Def. 1's sense
/// (Fig. 2.1 draws the force through the contact and the links as parallel), and the offset
/// torque is Eq. 2.1's business.
LimbSingularity LimbSingularityAngle(const Eigen::Vector3d& contact,
                                     const Eigen::Vector3d& force_direction,
                                     const std::vector<Eigen::Vector3d>& joint_origins,
                                     double coincide_tolerance = 0.01);

/// Eq. 2.1 as a measure over a closed kinematic loop.
struct LoopSingularity {
  bool valid = false;           ///< False when no motor could be measured or inputs mismatch.
  double angle_deg = 90.0;      ///< min over the measured motors, in [0°, 90°]; 0 = singular.
  int argmin = -1;              ///< The motor (a column index, an element of `motors`) of the min.
  std::vector<double> torques;  ///< τ_m per entry of `motors` [N·m or N].
  std::vector<double> angles_deg;  ///< Per entry of `motors`; NaN when skipped.
};

/// Eq. 2.1 measure. For each motor column m in `motors`, τ_m = Σ_i J_i[:, m] · F_i, i.e.
/// (Σ_i J_iᵀ F_i) · S_M with S_M selecting m, and the normalised
///   angle_m = asin(|τ_m| / Σ_i ‖J_i[:, m]‖ ‖F_i‖)  [deg],
/// which is 90° when every contact's force is aligned with its column (the motor receives all
/// it can) and 0° when the torques vanish, singly or by cancelling between contacts (Eq. 2.1's
/// singularity). For one contact it is 90° − the angle between F and the column, so with a
/// revolute joint it is Def. 1's angle between the force line and the lever from the joint.
/// Motors whose columns are all below `zero_tolerance` (in norm), or whose denominator is
/// (near) zero because the forces are, are skipped. `jacobians[i]` is the 3 × nv translational
/// Jacobian (world) of contact point i; `forces[i]` its force (world).
LoopSingularity ClosedLoopSingularityAngle(const std::vector<Eigen::MatrixXd>& jacobians,
                                           const std::vector<Eigen::Vector3d>& forces,
                                           const std::vector<int>& motors,
                                           double zero_tolerance = 1e-9);

/// Degrees ↔ the fraction of a motor's force it can apply, sin(angle) (§2.2's 10° ≈ 17 %).
double ForceFraction(double angle_deg);

}  // namespace ukemi::singularity
