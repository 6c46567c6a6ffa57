#include "controller/detection/impact_prediction.h"

#include <algorithm>
#include <cmath>

namespace ukemi::detection {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::string_view ToString(AccelerationSource source) {
  switch (source) {
    case AccelerationSource::kGiven:
      return "given";
    case AccelerationSource::kEstimated:
      return "estimated";
    case AccelerationSource::kGravity:
      return "gravity";
  }
  return "gravity";
}

ImpactPredictor::ImpactPredictor(std::vector<PlanarSurface> surfaces, ImpactPredictorParams params)
    : surfaces_(std::move(surfaces)), params_(params) {}

void ImpactPredictor::Reset() {
  history_.clear();
  last_ = ImpactPrediction{};
}

std::optional<Eigen::Vector3d> ImpactPredictor::EstimatedAcceleration(
    const std::string& limb) const {
  const auto it = history_.find(limb);
  if (it == history_.end()) return std::nullopt;
  return it->second.a;
}

bool ImpactPredictor::InsidePolygon(const PlanarSurface& surface, const Eigen::Vector2d& p) {
  const auto& poly = surface.polygon;
  const std::size_t n = poly.size();
  if (n == 0) return true;  // unbounded plane (the ground)
  if (n < 3) return false;  // a degenerate face has no area to land on
  constexpr double kTol = 1e-9;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % n] - poly[i];
    const Eigen::Vector2d w = p - poly[i];
    // Counter-clockwise polygon: inside is left of every edge (distance ≥ −tol).
    if (e.x() * w.y() - e.y() * w.x() < -kTol * e.norm()) return false;
  }
  return true;
}

double ImpactPredictor::TimeToSurface(const PlanarSurface& surface, const Eigen::Vector3d& p,
                                      const Eigen::Vector3d& v, const Eigen::Vector3d& a,
                                      double radius, double horizon, double touch_depth) {
  const double nn = surface.normal.norm();
  if (!(nn > 0.0)) return kInf;
  const Eigen::Vector3d n = surface.normal / nn;
  // Signed distance to contact along the constant-acceleration extrapolation (§3.5.1):
  // d(τ) = n·(p + vτ + aτ²/2 − o) − r = c2 τ² + c1 τ + c0.
  const double c0 = n.dot(p - surface.origin) - radius;
  const double c1 = n.dot(v);
  const double c2 = 0.5 * n.dot(a);
  auto position = [&](double tau) { return Eigen::Vector3d(p + v * tau + 0.5 * a * tau * tau); };
  auto inside = [&](double tau) { return InsidePolygon(surface, surface.ToPlane(position(tau))); };

  if (c0 <= 0.0 && c0 > -touch_depth && inside(0.0)) return 0.0;  // touching now

  double roots[2];
  int count = 0;
  if (c2 == 0.0) {
    if (c1 != 0.0) roots[count++] = -c0 / c1;
  } else {
    const double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc < 0.0) return kInf;
    // Numerically stable roots: q = −(c1 + sign(c1)·√disc)/2, τ = q/c2 and c0/q.
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
    roots[count++] = q / c2;
    if (q != 0.0) roots[count++] = c0 / q;
  }
  std::sort(roots, roots + count);
  for (int i = 0; i < count; ++i) {
    const double tau = roots[i];
    if (!(tau > 0.0) || tau > horizon) continue;
    if (c1 + 2.0 * c2 * tau > 0.0) continue;  // leaving the plane (coming out from behind)
    if (inside(tau)) return tau;
  }
  return kInf;
}

const ImpactPrediction& ImpactPredictor::Update(double t, const Eigen::Vector3d& gravity_W,
                                                const std::vector<LimbState>& limbs) {
  ImpactPrediction out;
  out.t = t;
  out.limbs.reserve(limbs.size());
  for (const LimbState& limb : limbs) {
    // Velocity history → acceleration: finite difference, first-order low-pass.
    auto it = history_.find(limb.name);
    if (it == history_.end()) {
      it = history_.emplace(limb.name, History{t, limb.v_W, std::nullopt}).first;
    } else {
      History& h = it->second;
      const double dt = t - h.t;
      if (dt > 0.0 && dt <= params_.max_sample_gap) {
        const Eigen::Vector3d a_raw = (limb.v_W - h.v) / dt;
        if (h.a) {
          const double alpha = dt / (params_.filter_time_constant + dt);
          *h.a += alpha * (a_raw - *h.a);
        } else {
          h.a = a_raw;
        }
        h.t = t;
        h.v = limb.v_W;
      } else if (dt != 0.0) {  // a gap, or time going back: restart (dt == 0: same tick)
        h = History{t, limb.v_W, std::nullopt};
      }
    }
    const History& h = it->second;

    LimbImpact li;
    li.name = limb.name;
    if (limb.a_W) {
      li.a_W = *limb.a_W;
      li.source = AccelerationSource::kGiven;
    } else if (params_.estimate_acceleration && h.a) {
      li.a_W = *h.a;
      li.source = AccelerationSource::kEstimated;
    } else {
      li.a_W = gravity_W;
      li.source = AccelerationSource::kGravity;
    }
    const double radius = limb.radius.value_or(params_.contact_radius);
    for (std::size_t i = 0; i < surfaces_.size() && !limb.in_contact; ++i) {
      const double tau = TimeToSurface(surfaces_[i], limb.p_W, limb.v_W, li.a_W, radius,
                                       params_.horizon, params_.touch_depth);
      if (tau < li.time_to_impact) {
        li.time_to_impact = tau;
        li.surface = static_cast<int>(i);
      }
    }
    if (limb.in_contact) {
      li.time_to_impact = 0.0;
      li.point_W = limb.p_W;
    } else if (li.surface >= 0) {
      const double tau = li.time_to_impact;
      li.point_W = limb.p_W + limb.v_W * tau + 0.5 * li.a_W * tau * tau;
    }
    li.touching = li.time_to_impact == 0.0;
    if (!li.touching && li.surface >= 0 &&
        (out.earliest < 0 ||
         li.time_to_impact < out.limbs[static_cast<std::size_t>(out.earliest)].time_to_impact)) {
      out.earliest = static_cast<int>(out.limbs.size());
    }
    out.limbs.push_back(std::move(li));
  }
  last_ = std::move(out);
  return last_;
}

}  // namespace ukemi::detection
