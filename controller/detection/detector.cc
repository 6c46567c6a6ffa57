#include "controller/detection/detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "controller/detection/support_polygon.h"

namespace ukemi::detection {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

template <typename... Args>
std::string Format(const char* fmt, Args... args) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

}  // namespace

bool FallDetector::Update(const FallSignals& signals) {
  std::string reason;
  double value = kNaN;
  const bool now = Evaluate(signals, value, reason);
  last_value_ = value;
  if (now && !detected_) {
    detected_ = true;
    detection_time_ = signals.t;
    reason_ = std::move(reason);
  }
  return detected_;
}

void FallDetector::Reset() {
  detected_ = false;
  detection_time_ = kNaN;
  reason_.clear();
  last_value_ = kNaN;
}

// ---- tilt (§1.3.1 limit angle, §2.5 15° threshold) ----

double TiltDetector::TiltAngle(const FallSignals& s) {
  const HorizontalFrame frame = HorizontalFrame::FromGravity(s.gravity_W);
  const Eigen::Vector3d up_W = s.R_WTorso * s.up_Torso;
  const double n = up_W.norm();
  if (!(n > 0.0)) return kNaN;
  // α = ∠(torso up, −g) (§1.3.1, §2.5).
  return std::acos(std::clamp(up_W.dot(frame.up) / n, -1.0, 1.0));
}

bool TiltDetector::Evaluate(const FallSignals& s, double& value, std::string& reason) {
  value = TiltAngle(s);
  if (!(value > threshold())) return false;
  reason = Format("tilt %.1f° > %.1f°", value * kRadToDeg, threshold() * kRadToDeg);
  return true;
}

// ---- com (§1.3.2 projection of the CoM) ----

bool ComDetector::Evaluate(const FallSignals& s, double& value, std::string& reason) {
  if (s.support_points_W.empty()) return false;  // no polygon to leave (value stays NaN)
  const HorizontalFrame frame = HorizontalFrame::FromGravity(s.gravity_W);
  const SupportPolygon polygon(s.support_points_W, frame);
  // G_proj of Eq. 1.3: the CoM projected along gravity.
  value = polygon.SignedDistance(frame.Project(s.p_WCom));
  if (!(value > threshold())) return false;
  reason = Format("CoM projection %.3f m outside the support polygon (margin %.3f m)", value,
                  threshold());
  return true;
}

// ---- capture (Pratt et al. 2006; anticipation as in §1.3.5-1.3.6) ----

double CaptureDetector::ComHeight(const FallSignals& s, const HorizontalFrame& frame) {
  const Eigen::Vector3d& n = s.support_plane_normal_W;
  const double nz = n.dot(frame.up);
  if (std::abs(nz) < 1e-6 * std::max(n.norm(), 1e-300)) return kNaN;
  // The vertical line through the CoM meets the plane at c − h·up: (c − h·up − p0)·n = 0.
  return (s.p_WCom - s.support_plane_point_W).dot(n) / nz;
}

std::optional<Eigen::Vector2d> CaptureDetector::CapturePoint(const FallSignals& s,
                                                             const HorizontalFrame& frame) {
  const double h = ComHeight(s, frame);
  if (!(h > 1e-3) || !(frame.g > 0.0)) return std::nullopt;
  const double omega = std::sqrt(frame.g / h);  // ω = √(g/h), linear inverted pendulum
  // ξ = c + ċ/ω, horizontal components (instantaneous capture point).
  return frame.Project(s.p_WCom) + frame.Project(s.v_WCom) / omega;
}

bool CaptureDetector::Evaluate(const FallSignals& s, double& value, std::string& reason) {
  if (s.support_points_W.empty()) return false;
  const HorizontalFrame frame = HorizontalFrame::FromGravity(s.gravity_W);
  const std::optional<Eigen::Vector2d> xi = CapturePoint(s, frame);
  if (!xi) return false;
  const SupportPolygon polygon(s.support_points_W, frame);
  value = polygon.SignedDistance(*xi);
  if (!(value > threshold())) return false;
  reason = Format("capture point %.3f m outside the support polygon (margin %.3f m)", value,
                  threshold());
  return true;
}

// ---- freefall ----

bool FreefallDetector::Evaluate(const FallSignals& s, double& value, std::string& reason) {
  const double g = s.gravity_W.norm();
  if (!(g > 0.0)) {
    count_ = 0;
    return false;
  }
  value = s.specific_force_Imu.norm() / g;  // [g]
  count_ = value < threshold() ? count_ + 1 : 0;
  if (count_ < ticks_) return false;
  reason = Format("specific force %.2f g < %.2f g for %d ticks", value, threshold(), count_);
  return true;
}

void FreefallDetector::Reset() {
  FallDetector::Reset();
  count_ = 0;
}

// ---- factory ----

const std::vector<std::string>& DetectorNames() {
  static const std::vector<std::string> names{"tilt", "com", "capture", "freefall"};
  return names;
}

std::optional<double> DefaultDetectorThreshold(const std::string& name) {
  if (name == "tilt") return TiltDetector::kDefaultThreshold;
  if (name == "com") return ComDetector::kDefaultThreshold;
  if (name == "capture") return CaptureDetector::kDefaultThreshold;
  if (name == "freefall") return FreefallDetector::kDefaultThreshold;
  return std::nullopt;
}

std::unique_ptr<FallDetector> MakeDetector(const std::string& name,
                                           std::optional<double> threshold) {
  const std::optional<double> def = DefaultDetectorThreshold(name);
  if (!def) return nullptr;
  const double th = threshold.value_or(*def);
  if (name == "tilt") return std::make_unique<TiltDetector>(th);
  if (name == "com") return std::make_unique<ComDetector>(th);
  if (name == "capture") return std::make_unique<CaptureDetector>(th);
  return std::make_unique<FreefallDetector>(th);
}

}  // namespace ukemi::detection
