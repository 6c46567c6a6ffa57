#pragma once
// Fall detectors (thesis §1.3, §2.5), chosen by name. Each watches one quantity of the
// FallSignals every control tick and latches once it crosses its threshold: from then on the
// fall is detected, with the detection time t_d (the t_d of Eq. 2.2) and a reason string.
//
//   tilt      angle between the torso up axis and −gravity > threshold   (default 15°, §2.5)
//   com       CoM ground projection outside the support polygon by > margin (0.05 m, §1.3.2)
//   capture   instantaneous capture point outside the support polygon by > margin (0.02 m)
//   freefall  ‖IMU specific force‖ < threshold·g for N consecutive ticks   (0.3 g, 3 ticks)
//
// `com` and `capture` never fire with no support points (no polygon to leave): in the air,
// `tilt` or `freefall` detect. See docs/controller.md, "Fall detection".
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "controller/detection/fall_signals.h"

namespace ukemi::detection {

class FallDetector {
 public:
  virtual ~FallDetector() = default;

  /// Evaluates this tick's signals. Returns whether a fall has been detected, at this tick or
  /// at an earlier one (latched: once true, true until Reset()).
  bool Update(const FallSignals& signals);

  bool detected() const { return detected_; }
  /// t_d: the time of the tick that detected the fall; NaN before.
  double detection_time() const { return detection_time_; }
  /// Why the fall was detected ("tilt 15.3° > 15°"); empty before.
  const std::string& reason() const { return reason_; }
  /// The watched quantity at the last Update (tilt angle [rad], signed distance outside the
  /// polygon [m], specific force [g]); NaN when undefined (e.g. no support). For logs.
  double last_value() const { return last_value_; }

  virtual std::string_view name() const = 0;
  /// The threshold this detector was built with (unit per detector, see MakeDetector).
  double threshold() const { return threshold_; }

  /// Forgets the detection (and any tick counter).
  virtual void Reset();

 protected:
  explicit FallDetector(double threshold) : threshold_(threshold) {}
  /// Whether this tick's signals indicate a fall; sets `value` (last_value) and, when it
  /// does, `reason`.
  virtual bool Evaluate(const FallSignals& signals, double& value, std::string& reason) = 0;

 private:
  double threshold_;
  bool detected_ = false;
  double detection_time_ = std::numeric_limits<double>::quiet_NaN();
  std::string reason_;
  double last_value_ = std::numeric_limits<double>::quiet_NaN();
};

/// §2.5: "the detection is triggered when the torso bending is bigger than a threshold of
/// 15°" (the limit angle of §1.3.1, measured here against gravity, not the ground normal).
class TiltDetector final : public FallDetector {
 public:
  explicit TiltDetector(double threshold_rad = kDefaultThreshold) : FallDetector(threshold_rad) {}
  static constexpr double kDefaultThreshold = 15.0 * 3.14159265358979323846 / 180.0;
  std::string_view name() const override { return "tilt"; }
  /// Angle [rad] between R_WTorso·up_Torso and −gravity.
  static double TiltAngle(const FallSignals& s);

 protected:
  bool Evaluate(const FallSignals& s, double& value, std::string& reason) override;
};

/// §1.3.2 (Fujiwara et al. 2004): the CoM projected along gravity leaves the support polygon.
class ComDetector final : public FallDetector {
 public:
  explicit ComDetector(double margin_m = kDefaultThreshold) : FallDetector(margin_m) {}
  static constexpr double kDefaultThreshold = 0.05;
  std::string_view name() const override { return "com"; }

 protected:
  bool Evaluate(const FallSignals& s, double& value, std::string& reason) override;
};

/// The instantaneous capture point (Pratt et al. 2006) ξ = c_h + ċ_h/ω, ω = √(g/h), h the CoM
/// height above the support plane along gravity, leaves the support polygon. An anticipating
/// detector in the spirit of §1.3.5–1.3.6 (not in the thesis itself).
class CaptureDetector final : public FallDetector {
 public:
  explicit CaptureDetector(double margin_m = kDefaultThreshold) : FallDetector(margin_m) {}
  static constexpr double kDefaultThreshold = 0.02;
  std::string_view name() const override { return "capture"; }
  /// CoM height [m] above the support plane, measured along gravity (NaN if the plane is
  /// vertical).
  static double ComHeight(const FallSignals& s, const HorizontalFrame& frame);
  /// The capture point, 2-D coordinates of `frame`; nullopt if h ≤ 1 mm or g = 0.
  static std::optional<Eigen::Vector2d> CapturePoint(const FallSignals& s,
                                                     const HorizontalFrame& frame);

 protected:
  bool Evaluate(const FallSignals& s, double& value, std::string& reason) override;
};

/// Free fall: the accelerometer reads ≈ 0 when the whole robot accelerates with gravity
/// (a drop, a slip off an edge). Support points are not required to be empty.
class FreefallDetector final : public FallDetector {
 public:
  explicit FreefallDetector(double threshold_g = kDefaultThreshold, int ticks = kDefaultTicks)
      : FallDetector(threshold_g), ticks_(ticks < 1 ? 1 : ticks) {}
  static constexpr double kDefaultThreshold = 0.3;
  static constexpr int kDefaultTicks = 3;
  std::string_view name() const override { return "freefall"; }
  int ticks() const { return ticks_; }
  void Reset() override;

 protected:
  bool Evaluate(const FallSignals& s, double& value, std::string& reason) override;

 private:
  int ticks_;
  int count_ = 0;
};

/// Detector names accepted by MakeDetector, in a stable order: tilt, com, capture, freefall.
const std::vector<std::string>& DetectorNames();

/// The detector of that name with `threshold` in its own unit (tilt: rad; com and capture:
/// margin in m; freefall: fraction of g), or its default. nullptr for an unknown name.
std::unique_ptr<FallDetector> MakeDetector(const std::string& name,
                                           std::optional<double> threshold = std::nullopt);

/// The default threshold of a detector (unit as in MakeDetector); nullopt if unknown.
std::optional<double> DefaultDetectorThreshold(const std::string& name);

}  // namespace ukemi::detection
