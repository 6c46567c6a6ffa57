#include "controller/fall/detection_stage.h"

#include <stdexcept>

#include "controller/fall/contacts.h"
#include "controller/fall/environment.h"

namespace ukemi::fall {

DetectionStage::DetectionStage(DetectionConfig config, const std::vector<PlanarSurface>& surfaces,
                               const Eigen::Vector3d& gravity)
    : config_(std::move(config)), surfaces_(surfaces), gravity_(gravity) {
  detector_ = detection::MakeDetector(config_.detector, config_.detector_threshold);
  if (!detector_)
    throw std::invalid_argument("FallController: unknown detector '" + config_.detector + "'");
}

detection::FallSignals DetectionStage::Signals(const SensorReadings& s) const {
  // The IMU's attitude, as on the real robot (§2.5: "the IMU threshold (z-axis > 15 deg)"); the
  // IMU frame's axes are the base's (x forward, z up).
  detection::FallSignals f;
  f.t = s.t;
  f.R_WTorso = s.imu_pose.R;
  f.up_Torso = Eigen::Vector3d::UnitZ();
  f.forward_Torso = Eigen::Vector3d::UnitX();
  f.p_WCom = s.com;
  f.v_WCom = s.com_velocity;
  f.specific_force_Imu = s.imu_specific_force;
  f.gravity_W = gravity_;
  for (const ContactSample& c : s.contacts)
    if (Loaded(c)) f.support_points_W.push_back(c.point_W);
  const int support = SupportSurface(surfaces_, s.com);
  if (support >= 0) {
    f.support_plane_point_W = surfaces_[static_cast<size_t>(support)].origin;
    f.support_plane_normal_W = surfaces_[static_cast<size_t>(support)].normal;
  }
  return f;
}

bool DetectionStage::Watch(const SensorReadings& s) { return detector_->Update(Signals(s)); }

void DetectionStage::Start(const SensorReadings& s, ControllerLog& log) {
  detection_time_ = s.t;
  direction_.Start(Signals(s));
  log.events.push_back({s.t, "fall detected: " + detector_->reason()});
}

const detection::FallDirection& DetectionStage::Direction(const SensorReadings& s) {
  return direction_.Update(Signals(s));
}

}  // namespace ukemi::fall
