#pragma once
// The 1-dof analysis of the post-impact gains (thesis §3.3.1, Eq. 3.10–3.16): a mass m held by a
// PD "motor" of stiffness K and damping B under gravity g, just after an impact.
//
//   m z̈ − K (z_ref − z) − B (ż_ref − ż) + m g = 0                                   (Eq. 3.10)
//
// with z_ref = z(0) = 0 (the position just before the impact), ż_ref = 0 and ż(0) = v0 (the
// velocity the impact left in the joint; v0 = −5 m/s in Eq. 3.12). The motor force is
// f = K (z_ref − z) − B ż (Eq. 3.15), so m z̈ = f − m g. γ = B² − 4 m K separates the regimes:
// over-damped γ > 0 (Eq. 3.11, the only one the thesis writes out), critically damped γ = 0,
// under-damped γ < 0 (oscillating). All three are written here in one form,
//
//   z(t) − z_eq = e^{−αt} [ (z(0) − z_eq) C(t) + (ż(0) + α (z(0) − z_eq)) S(t) ],
//   α = B / 2m,  ω = √|γ| / 2m,  z_eq = −m g / K,
//   C = cosh ωt, S = sinh(ωt)/ω (γ > 0);  C = 1, S = t (γ = 0);  C = cos ωt, S = sin(ωt)/ω (γ < 0),
//
// which for γ > 0 is Eq. 3.11 regrouped (e^{−αt} cosh ωt = ½(e^{−(B−√γ)t/2m} + e^{−(B+√γ)t/2m})),
// evaluated without the cancellation Eq. 3.11's 1/√γ terms suffer near γ = 0. ż, z̈ and the jerk
// obey the same homogeneous equation, hence the same form with their own initial values.
//
// Note on the printed equations: Eq. 3.11 and 3.13 as printed give z(0) = −10/√γ ≠ 0 (the second
// term's K ż(0) sign is flipped; it must read (B g + 2 K ż(0) − √γ g) m / 2√γK), Eq. 3.14 inherits
// it (ż(0) = 5B/√γ). Eq. 3.15 and 3.16 are printed correctly. The forms here satisfy z(0) = 0,
// ż(0) = v0 and match Eq. 3.13 (corrected), 3.15 and 3.16 (tests/controller/gains/one_dof_test.cc).
#include <optional>

namespace ukemi::gains {

/// Standard gravity of Eq. 3.12 [m/s²].
inline constexpr double kThesisGravity = 9.81;

/// Eq. 3.10's parameters. z(0) = z_ref = 0 and ż_ref = 0 as in the thesis.
struct OneDofSystem {
  double mass = 1.0;                ///< m > 0 [kg]
  double stiffness = 0.0;           ///< K ≥ 0 [N/m]
  double damping = 0.0;             ///< B ≥ 0 [N·s/m]
  double v0 = -5.0;                 ///< ż(0) just after the impact [m/s]
  double gravity = kThesisGravity;  ///< g ≥ 0 [m/s²], acting towards −z
};

enum class DampingRegime { kUnderDamped, kCriticallyDamped, kOverDamped };

/// γ = B² − 4 m K (Eq. 3.11).
double Gamma(const OneDofSystem& s);
/// The sign of γ; |γ| ≤ 1e-12 (B² + 4 m K) counts as critical.
DampingRegime Regime(const OneDofSystem& s);

/// Position z(t), t ≥ 0 (Eq. 3.11; Eq. 3.13 with the values of Eq. 3.12). K = 0 is handled
/// (no spring: the mass sinks at the terminal velocity −m g / B).
double Position(const OneDofSystem& s, double t);
/// Velocity ż(t) (Eq. 3.14).
double Velocity(const OneDofSystem& s, double t);
/// Acceleration z̈(t) = (f(t) − m g) / m (Eq. 3.10).
double Acceleration(const OneDofSystem& s, double t);
/// Motor force f(t) = K (z_ref − z) − B ż = m (z̈ + g) (Eq. 3.15).
double Force(const OneDofSystem& s, double t);

/// The overshoot time t_os of Eq. 3.16: the first t > 0 at which ż(t) = 0 (the velocity
/// changes sign, i.e. the mass turns back). None if ż never vanishes for t > 0 (e.g. an
/// over-damped system settling monotonically to z_eq).
std::optional<double> OvershootTime(const OneDofSystem& s);

/// Extremum of a quantity over t ∈ [0, ∞): the value and where it is reached. An extremum only
/// approached as t → ∞ (e.g. z → z_eq) has time = +inf; an unbounded one has value ±inf.
struct Extremum {
  double value = 0.0;
  double time = 0.0;
};
struct Extrema {
  Extremum min, max;
};

/// Extrema of z(t) over t ≥ 0 (for the joint limit, Eq. 3.17): candidates t = 0, the stationary
/// points of z (t_os of Eq. 3.16, and in the under-damped case the next one, t_os + π/ω: later
/// ones are smaller by e^{−απ/ω}) and the limit t → ∞.
Extrema PositionExtrema(const OneDofSystem& s);
/// Extrema of f(t) over t ≥ 0 (for the force limit, Eq. 3.18): candidates t = 0 (f(0) = −B v0,
/// the thesis's assumption), the stationary points of f (zeros of the jerk) and t → ∞ (f → m g).
Extrema ForceExtrema(const OneDofSystem& s);

}  // namespace ukemi::gains
