#include "controller/gains/one_dof.h"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace ukemi::gains {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Sinhc(double x) { return x == 0.0 ? 1.0 : std::sinh(x) / x; }
double Sinc(double x) { return x == 0.0 ? 1.0 : std::sin(x) / x; }
double Atanhc(double u) { return u == 0.0 ? 1.0 : std::atanh(u) / u; }
double Atanc(double u) { return u == 0.0 ? 1.0 : std::atan(u) / u; }

/// The characteristic roots of m s² + B s + K = 0 (Eq. 3.10): s = −α ± ω (γ > 0), −α ± iω (γ < 0).
struct Mode {
  DampingRegime regime;
  double alpha;  ///< α = B / 2m
  double w0sq;   ///< K / m
  double w;      ///< ω = √|γ| / 2m (0 when critical)
  double slow;   ///< over-damped: the slow rate α − ω = (K/m) / (α + ω), without cancellation
};

Mode MakeMode(const OneDofSystem& s) {
  if (!(s.mass > 0.0) || !std::isfinite(s.mass))
    throw std::invalid_argument("1-dof system: the mass must be positive and finite");
  if (!(s.stiffness >= 0.0) || !std::isfinite(s.stiffness) || !(s.damping >= 0.0) ||
      !std::isfinite(s.damping))
    throw std::invalid_argument("1-dof system: K and B must be finite and non-negative");
  Mode mode{};
  mode.regime = Regime(s);
  mode.alpha = s.damping / (2.0 * s.mass);
  mode.w0sq = s.stiffness / s.mass;
  mode.w = mode.regime == DampingRegime::kCriticallyDamped
               ? 0.0
               : std::sqrt(std::abs(Gamma(s))) / (2.0 * s.mass);
  mode.slow = mode.alpha + mode.w > 0.0 ? mode.w0sq / (mode.alpha + mode.w) : 0.0;
  return mode;
}

/// e^{−αt} C(t) and e^{−αt} S(t) of the header's unified form.
struct Basis {
  double ec, es;
};

Basis Evaluate(const Mode& m, double t) {
  switch (m.regime) {
    case DampingRegime::kOverDamped: {
      const double x = m.w * t;
      if (x < 0.5) {
        const double e = std::exp(-m.alpha * t);
        return {e * std::cosh(x), e * t * Sinhc(x)};
      }
      // Eq. 3.11's two exponentials, e^{−(B∓√γ)t/2m}.
      const double e1 = std::exp(-m.slow * t), e2 = std::exp(-(m.alpha + m.w) * t);
      return {0.5 * (e1 + e2), (e1 - e2) / (2.0 * m.w)};
    }
    case DampingRegime::kCriticallyDamped: {
      const double e = std::exp(-m.alpha * t);
      return {e, e * t};
    }
    case DampingRegime::kUnderDamped: {
      const double x = m.w * t, e = std::exp(-m.alpha * t);
      return {e * std::cos(x), e * t * Sinc(x)};
    }
  }
  return {0.0, 0.0};
}

/// y(t) for y solving the homogeneous m ÿ + B ẏ + K y = 0 with y(0) = y0, ẏ(0) = yd0.
double Homogeneous(const Mode& m, double y0, double yd0, double t) {
  const Basis b = Evaluate(m, t);
  return y0 * b.ec + (yd0 + m.alpha * y0) * b.es;
}

/// The first t > 0 with y(t) = 0 for the y of Homogeneous: y0 C(t) + p S(t) = 0, p = ẏ(0) + α y0.
std::optional<double> FirstZero(const Mode& m, double y0, double yd0) {
  const double p = yd0 + m.alpha * y0;
  if (p == 0.0) {
    // y0 C(t) = 0: only cos ωt vanishes.
    if (m.regime == DampingRegime::kUnderDamped && y0 != 0.0) return std::numbers::pi / (2.0 * m.w);
    return std::nullopt;
  }
  const double r = -y0 / p;  // The critical-damping root; the others tend to it as ω → 0.
  const double u = r * m.w;
  switch (m.regime) {
    case DampingRegime::kOverDamped:  // tanh ωt = u
      if (r <= 0.0 || u >= 1.0) return std::nullopt;
      return r * Atanhc(u);
    case DampingRegime::kCriticallyDamped:  // y0 + p t = 0
      if (r <= 0.0) return std::nullopt;
      return r;
    case DampingRegime::kUnderDamped:  // tan ωt = u, first positive root
      if (u > 0.0) return r * Atanc(u);
      return (std::atan(u) + std::numbers::pi) / m.w;
  }
  return std::nullopt;
}

/// Successive derivatives of z at t = 0 (Eq. 3.10 differentiated): z̈(0), z⃛(0), z⁗(0).
struct InitialDerivatives {
  double a0, j0, s0;
};

InitialDerivatives Derivatives(const OneDofSystem& s, const Mode& m) {
  InitialDerivatives d{};
  d.a0 = -2.0 * m.alpha * s.v0 - s.gravity;  // z(0) = 0
  d.j0 = -2.0 * m.alpha * d.a0 - m.w0sq * s.v0;
  d.s0 = -2.0 * m.alpha * d.j0 - m.w0sq * d.a0;
  return d;
}

/// Minimum and maximum of `f` over `times` (entries may be absent) and over the limit value.
template <typename F>
Extrema ExtremaOver(F f, std::initializer_list<std::optional<double>> times,
                    std::optional<double> limit) {
  Extrema e;
  e.min = {kInf, 0.0};
  e.max = {-kInf, 0.0};
  for (const std::optional<double>& t : times) {
    if (!t) continue;
    const double v = f(*t);
    if (v < e.min.value) e.min = {v, *t};
    if (v > e.max.value) e.max = {v, *t};
  }
  if (limit) {
    if (*limit < e.min.value) e.min = {*limit, kInf};
    if (*limit > e.max.value) e.max = {*limit, kInf};
  }
  return e;
}

}  // namespace

double Gamma(const OneDofSystem& s) {
  return s.damping * s.damping - 4.0 * s.mass * s.stiffness;  // Eq. 3.11
}

DampingRegime Regime(const OneDofSystem& s) {
  const double gamma = Gamma(s);
  const double scale = s.damping * s.damping + 4.0 * s.mass * s.stiffness;
  if (std::abs(gamma) <= 1e-12 * scale) return DampingRegime::kCriticallyDamped;
  return gamma > 0.0 ? DampingRegime::kOverDamped : DampingRegime::kUnderDamped;
}

double Position(const OneDofSystem& s, double t) {
  const Mode m = MakeMode(s);
  if (s.stiffness > 0.0) {
    // Eq. 3.11: z = z_eq + e^{−αt}[(z(0) − z_eq) C + (v0 + α (z(0) − z_eq)) S], z_eq = −m g / K.
    const double delta = s.gravity / m.w0sq;
    const Basis b = Evaluate(m, t);
    return s.v0 * b.es + delta * (b.ec + m.alpha * b.es - 1.0);
  }
  // K = 0 in Eq. 3.10: m z̈ = −B ż − m g.
  const double beta = 2.0 * m.alpha;
  if (beta > 0.0)
    return (s.v0 + s.gravity / beta) * (-std::expm1(-beta * t)) / beta - s.gravity / beta * t;
  return s.v0 * t - 0.5 * s.gravity * t * t;
}

double Velocity(const OneDofSystem& s, double t) {
  const Mode m = MakeMode(s);
  return Homogeneous(m, s.v0, Derivatives(s, m).a0, t);  // Eq. 3.14
}

double Acceleration(const OneDofSystem& s, double t) {
  const Mode m = MakeMode(s);
  const InitialDerivatives d = Derivatives(s, m);
  return Homogeneous(m, d.a0, d.j0, t);  // Eq. 3.10 differentiated once
}

double Force(const OneDofSystem& s, double t) {
  return s.mass * (Acceleration(s, t) + s.gravity);  // Eq. 3.15 (with Eq. 3.10)
}

std::optional<double> OvershootTime(const OneDofSystem& s) {
  const Mode m = MakeMode(s);
  return FirstZero(m, s.v0, Derivatives(s, m).a0);  // Eq. 3.16: ż(t_os) = 0
}

Extrema PositionExtrema(const OneDofSystem& s) {
  const Mode m = MakeMode(s);
  const std::optional<double> t1 = OvershootTime(s);
  std::optional<double> t2;
  if (t1 && m.regime == DampingRegime::kUnderDamped) t2 = *t1 + std::numbers::pi / m.w;
  std::optional<double> limit;
  if (s.stiffness > 0.0 && s.damping > 0.0) {
    limit = -s.mass * s.gravity / s.stiffness;  // z_eq
  } else if (s.stiffness == 0.0) {
    if (s.gravity > 0.0)
      limit = -kInf;
    else if (s.damping > 0.0)
      limit = s.v0 * s.mass / s.damping;
    else
      limit = s.v0 == 0.0 ? 0.0 : std::copysign(kInf, s.v0);
  }  // K > 0, B = 0: an undamped oscillation, its extremes are at t1 and t2.
  return ExtremaOver([&](double t) { return Position(s, t); }, {0.0, t1, t2}, limit);
}

Extrema ForceExtrema(const OneDofSystem& s) {
  const Mode m = MakeMode(s);
  const InitialDerivatives d = Derivatives(s, m);
  const std::optional<double> t1 = FirstZero(m, d.j0, d.s0);  // ḟ = m z⃛ = 0
  std::optional<double> t2;
  if (t1 && m.regime == DampingRegime::kUnderDamped) t2 = *t1 + std::numbers::pi / m.w;
  std::optional<double> limit;
  if (s.damping > 0.0) limit = s.mass * s.gravity;  // f → m g as z → z_eq (or ż → −m g / B)
  return ExtremaOver([&](double t) { return Force(s, t); }, {0.0, t1, t2}, limit);
}

}  // namespace ukemi::gains
