#pragma once
// What a PD servo sampled at the control period keeps stable on the inertia it moves: the
// per-joint bounds K̄, B̄ of Eq. 3.24, which the thesis leaves open (§3.3.2 uses constants), and
// the stability cap of the servo gains `ukemi robot init` drafts (docs/controller.md "Gains a
// servo can follow"). Header-only: no Simbody, no Eigen.

namespace ukemi::gains {

/// The share of the stability limit a bound keeps: half, for the inertia's change with the
/// posture and with the contacts after an impact, and for the servo's own delay.
inline constexpr double kPdStabilityShare = 0.5;

struct PdBounds {
  double K = 0;  ///< [N·m/rad] (or N/m)
  double B = 0;  ///< [N·m·s/rad] (or N·s/m)
};

/// τ = −K x − B ẋ held over each period T (zero-order hold) on an inertia I is stable, by Jury's
/// test on its 2 × 2 transition matrix, if and only if K T / 2 < B < 2 I / T; with B critical
/// (2√(K I)) the right-hand bound is K < I / T². The bounds are `share` of each limit:
/// K ≤ share · I / T², B ≤ share · 2 I / T. I ≤ 0 or T ≤ 0 gives {0, 0}.
inline PdBounds StablePdBounds(double inertia, double period, double share = kPdStabilityShare) {
  if (!(inertia > 0) || !(period > 0)) return {};
  return {share * inertia / (period * period), share * 2.0 * inertia / period};
}

}  // namespace ukemi::gains
