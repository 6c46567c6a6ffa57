#pragma once
// Impact prediction (thesis §3.5.1): every tick after detection, the time until each landing
// limb reaches a candidate surface, so that the gains can be set to 0 "2 to 3 control loop
// time step" before the impact. Each limb point is extrapolated with a constant acceleration
// (given, estimated from its velocity history, or gravity) and intersected with each
// PlanarSurface (controller/landing/surface.h) inside its polygon.
#include <Eigen/Core>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controller/landing/surface.h"

namespace ukemi::detection {

/// One landing limb point this tick (a hand, a knee, a foot, an elbow...).
struct LimbState {
  std::string name;                               ///< Also the key of its velocity history.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< Position, world [m].
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  ///< Velocity, world [m/s].
  std::optional<Eigen::Vector3d> a_W;             ///< Acceleration if known [m/s²].
  std::optional<double> radius;                   ///< Contact radius [m]; default: params.
  /// The caller knows it touches the environment now (e.g. a foot still on the ground at
  /// detection): reported as touching, not predicted.
  bool in_contact = false;
};

enum class AccelerationSource {
  kGiven,      ///< LimbState::a_W.
  kEstimated,  ///< Low-passed finite difference of the velocity history.
  kGravity,    ///< Ballistic (no history yet, or estimation off).
};
std::string_view ToString(AccelerationSource source);

struct LimbImpact {
  std::string name;
  /// Time [s] until the limb reaches a surface; 0 if touching now; +inf if not within the
  /// horizon.
  double time_to_impact = std::numeric_limits<double>::infinity();
  int surface = -1;  ///< Index into the predictor's surfaces; −1 if none.
  /// Predicted position of the limb point at the impact, world; NaN if none.
  Eigen::Vector3d point_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();  ///< The acceleration extrapolated with.
  AccelerationSource source = AccelerationSource::kGravity;
  /// Touching now (LimbState::in_contact, or within the contact radius of a surface over its
  /// polygon): time_to_impact is 0 and the limb is not a candidate for `earliest`.
  bool touching = false;
};

struct ImpactPrediction {
  double t = 0.0;
  std::vector<LimbImpact> limbs;  ///< In the order of the LimbStates passed.
  /// Index into limbs of the first upcoming impact among the limbs not touching yet (a limb
  /// that already touches has had its impact, or is a support); −1 if none.
  int earliest = -1;

  double time_to_impact() const {
    return earliest < 0 ? std::numeric_limits<double>::infinity()
                        : limbs[static_cast<std::size_t>(earliest)].time_to_impact;
  }
  /// Whether an impact of a limb not touching yet is predicted within `dt` [s] (e.g. 3
  /// control periods, §3.5.1).
  bool ImpactWithin(double dt) const { return time_to_impact() <= dt; }
};

struct ImpactPredictorParams {
  double horizon = 1.5;         ///< [s]: no impact within it → +inf.
  double contact_radius = 0.0;  ///< [m]: impact when signed distance ≤ radius.
  /// A point already at signed distance in (radius − this, radius] of a surface, over its
  /// polygon, is touching it now (time 0); deeper, it is behind the surface and ignored
  /// until it comes back out [m].
  double touch_depth = 0.02;
  /// Use the limb's own acceleration estimated from its velocity history (else gravity).
  bool estimate_acceleration = true;
  /// Time constant of the first-order low-pass on the finite-difference acceleration [s].
  double filter_time_constant = 0.01;
  /// Velocity samples more than this apart [s] (or going back in time) restart the history.
  double max_sample_gap = 0.1;
};

class ImpactPredictor {
 public:
  explicit ImpactPredictor(std::vector<PlanarSurface> surfaces, ImpactPredictorParams params = {});

  const std::vector<PlanarSurface>& surfaces() const { return surfaces_; }
  /// Replaces the candidate surfaces (keeps the velocity histories).
  void set_surfaces(std::vector<PlanarSurface> surfaces) { surfaces_ = std::move(surfaces); }
  const ImpactPredictorParams& params() const { return params_; }

  /// Predicts the impacts of these limbs at time t under gravity_W, and records their
  /// velocities for the acceleration estimate (call it every tick, also before the
  /// detection, so that the estimate is warm at t_d).
  const ImpactPrediction& Update(double t, const Eigen::Vector3d& gravity_W,
                                 const std::vector<LimbState>& limbs);
  const ImpactPrediction& last() const { return last_; }
  /// The current acceleration estimate of a limb (nullopt before two samples).
  std::optional<Eigen::Vector3d> EstimatedAcceleration(const std::string& limb) const;
  /// Forgets the velocity histories.
  void Reset();

  /// First time τ in [0, horizon] at which p + vτ + aτ²/2 comes within `radius` of
  /// `surface` from its normal side, inside its polygon; +inf if none. The
  /// building block of Update.
  static double TimeToSurface(const PlanarSurface& surface, const Eigen::Vector3d& p,
                              const Eigen::Vector3d& v, const Eigen::Vector3d& a, double radius,
                              double horizon, double touch_depth);
  /// Whether a point of the plane (its (u, v) coordinates) lies inside the surface's convex
  /// polygon (an empty polygon: the whole plane).
  static bool InsidePolygon(const PlanarSurface& surface, const Eigen::Vector2d& p_S);

 private:
  struct History {
    double t = 0.0;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    std::optional<Eigen::Vector3d> a;  // filtered
  };
  std::vector<PlanarSurface> surfaces_;
  ImpactPredictorParams params_;
  std::map<std::string, History> history_;
  ImpactPrediction last_;
};

}  // namespace ukemi::detection
