#include "controller/detection/fall_direction.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace ukemi::detection {

std::string_view ToString(FallDirectionSource source) {
  switch (source) {
    case FallDirectionSource::kNone:
      return "none";
    case FallDirectionSource::kComDisplacement:
      return "com-displacement";
    case FallDirectionSource::kComVelocity:
      return "com-velocity";
    case FallDirectionSource::kTorsoTilt:
      return "torso-tilt";
    case FallDirectionSource::kPrevious:
      return "previous";
  }
  return "none";
}

std::string_view ToString(FallClass c) {
  switch (c) {
    case FallClass::kFront:
      return "front";
    case FallClass::kBack:
      return "back";
    case FallClass::kSideLeft:
      return "side-left";
    case FallClass::kSideRight:
      return "side-right";
    case FallClass::kUnknown:
      return "unknown";
  }
  return "unknown";
}

void FallDirectionEstimator::Start(const FallSignals& at_detection) {
  const HorizontalFrame frame = HorizontalFrame::FromGravity(at_detection.gravity_W);
  com_at_detection_ = frame.Project(at_detection.p_WCom);  // com r_0^{t_d} (Eq. 2.2)
  started_ = true;
  have_valid_ = false;
  last_ = FallDirection{};
  last_.t = at_detection.t;
}

void FallDirectionEstimator::Reset() {
  started_ = false;
  have_valid_ = false;
  last_ = FallDirection{};
}

Eigen::Vector3d FallDirectionEstimator::TorsoHeading(const FallSignals& s,
                                                     const HorizontalFrame& frame) {
  const Eigen::Vector3d fwd_W = s.R_WTorso * s.forward_Torso.normalized();
  const Eigen::Vector3d fwd_h = frame.Horizontal(fwd_W);
  if (fwd_h.norm() >= 0.1) return fwd_h.normalized();
  // Forward nearly vertical (lying face down or on the back): heading from the left axis,
  // which stays horizontal under pure pitch.
  const Eigen::Vector3d left_W =
      s.R_WTorso * s.up_Torso.normalized().cross(s.forward_Torso.normalized());
  const Eigen::Vector3d heading = frame.Horizontal(left_W).cross(frame.up);
  if (heading.norm() < 1e-6) return Eigen::Vector3d::Zero();
  return heading.normalized();
}

FallClass FallDirectionEstimator::Classify(double theta, double half) {
  if (!std::isfinite(theta)) return FallClass::kUnknown;
  const double a = std::abs(theta);
  if (a <= half) return FallClass::kFront;
  if (a >= 3.14159265358979323846 - half) return FallClass::kBack;
  return theta > 0.0 ? FallClass::kSideLeft : FallClass::kSideRight;
}

const FallDirection& FallDirectionEstimator::Update(const FallSignals& s) {
  if (!started_) Start(s);
  const HorizontalFrame frame = HorizontalFrame::FromGravity(s.gravity_W);
  FallDirection out;
  out.t = s.t;

  // Eq. 2.2: d^f = (com r_0^t − com r_0^{t_d}) / ‖com r_0^t − com r_0^{t_d}‖.
  const Eigen::Vector2d disp = frame.Project(s.p_WCom) - com_at_detection_;
  out.com_displacement = disp.norm();
  const Eigen::Vector3d v_h = frame.Horizontal(s.v_WCom);
  const Eigen::Vector3d up_W = s.R_WTorso * s.up_Torso.normalized();
  const Eigen::Vector3d tilt_h = frame.Horizontal(up_W);
  if (out.com_displacement >= params_.min_com_displacement) {
    out.d_f_W = frame.Lift(disp / out.com_displacement);
    out.source = FallDirectionSource::kComDisplacement;
  } else if (v_h.norm() >= params_.min_com_speed) {  // fallback 1: where the CoM heads
    out.d_f_W = v_h.normalized();
    out.source = FallDirectionSource::kComVelocity;
  } else if (tilt_h.norm() >= params_.min_tilt) {  // fallback 2: where the torso leans
    out.d_f_W = tilt_h.normalized();
    out.source = FallDirectionSource::kTorsoTilt;
  } else if (have_valid_) {
    out.d_f_W = last_.d_f_W;
    out.source = FallDirectionSource::kPrevious;
  }
  if (out.source != FallDirectionSource::kNone) have_valid_ = true;

  // §2.3.1: θ = ∠(d^t, d^f), signed about up; Fig. 2.3 classes.
  out.d_t_W = TorsoHeading(s, frame);
  if (out.source == FallDirectionSource::kNone || out.d_t_W.isZero()) {
    out.theta = std::numeric_limits<double>::quiet_NaN();
  } else {
    out.theta = std::atan2(out.d_t_W.cross(out.d_f_W).dot(frame.up), out.d_t_W.dot(out.d_f_W));
  }
  out.fall_class = Classify(out.theta, params_.front_back_half_angle);
  last_ = out;
  return last_;
}

}  // namespace ukemi::detection
