#pragma once
// The fall direction d^f (thesis §2.3.1, Eq. 2.2), computed in closed loop after detection,
// and the fall's class relative to the torso (Fig. 2.3: front, back, left or right side).
#include <Eigen/Core>
#include <string_view>

#include "controller/detection/fall_signals.h"

namespace ukemi::detection {

/// Where d^f came from this tick.
enum class FallDirectionSource {
  kNone,             ///< Nothing usable yet (CoM still, torso upright).
  kComDisplacement,  ///< Eq. 2.2: CoM projection now − at detection.
  kComVelocity,      ///< Fallback: horizontal CoM velocity.
  kTorsoTilt,        ///< Fallback: horizontal projection of the torso up axis.
  kPrevious,         ///< Nothing usable this tick: the last valid d^f is kept.
};

/// Fig. 2.3: FF, BF and right/left SF, from the angle θ between d^t and d^f.
enum class FallClass { kUnknown, kFront, kBack, kSideLeft, kSideRight };

std::string_view ToString(FallDirectionSource source);
std::string_view ToString(FallClass c);  ///< "front", "back", "side-left", "side-right", "unknown"

struct FallDirection {
  double t = 0.0;
  /// d^f: unit, orthogonal to gravity, world frame; zero when source == kNone.
  Eigen::Vector3d d_f_W = Eigen::Vector3d::Zero();
  FallDirectionSource source = FallDirectionSource::kNone;
  /// ‖com r_0^t − com r_0^{t_d}‖ [m] (the denominator of Eq. 2.2).
  double com_displacement = 0.0;
  /// d^t: the torso forward axis projected on the gravity-orthogonal plane, unit, world;
  /// zero if undefined (see FallDirectionEstimator).
  Eigen::Vector3d d_t_W = Eigen::Vector3d::Zero();
  /// θ = ∠(d^t, d^f) signed about up (counter-clockwise positive: d^f to the torso's left),
  /// in (−π, π] [rad]; NaN if d^t or d^f is undefined. |θ| is the θ of §2.3.1.
  double theta = 0.0;
  FallClass fall_class = FallClass::kUnknown;
};

struct FallDirectionParams {
  /// Below this CoM displacement since t_d [m], Eq. 2.2 is too noisy: fall back.
  double min_com_displacement = 1e-3;
  /// Below this horizontal CoM speed [m/s], the velocity fallback is not used.
  double min_com_speed = 1e-3;
  /// Below this horizontal component of the unit torso up axis (sin of the tilt), the tilt
  /// fallback is not used.
  double min_tilt = 1e-3;
  /// |θ| ≤ this → front; |θ| ≥ π − this → back; otherwise side [rad].
  double front_back_half_angle = 45.0 * 3.14159265358979323846 / 180.0;
};

class FallDirectionEstimator {
 public:
  explicit FallDirectionEstimator(FallDirectionParams params = {}) : params_(params) {}

  /// Records com r_0^{t_d}: call with the signals of the detection tick.
  void Start(const FallSignals& at_detection);
  bool started() const { return started_; }
  /// Updates d^f (Eq. 2.2) every tick after detection. Starts at this tick if not started.
  const FallDirection& Update(const FallSignals& signals);
  const FallDirection& last() const { return last_; }
  void Reset();

  /// d^t of these signals (zero if undefined): the torso forward axis projected on the
  /// gravity-orthogonal plane; if it is nearly vertical (|proj| < 0.1, torso pitched ~90°),
  /// the heading given by the torso left axis (up × forward) instead: left_h × up.
  static Eigen::Vector3d TorsoHeading(const FallSignals& s, const HorizontalFrame& frame);
  /// Class of a fall from θ (NaN → kUnknown).
  static FallClass Classify(double theta, double front_back_half_angle);

 private:
  FallDirectionParams params_;
  bool started_ = false;
  Eigen::Vector2d com_at_detection_ = Eigen::Vector2d::Zero();  // com r_0^{t_d}, 2-D
  FallDirection last_;
  bool have_valid_ = false;
};

}  // namespace ukemi::detection
